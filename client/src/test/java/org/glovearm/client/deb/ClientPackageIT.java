// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.glovearm.client.deb.DebianPackage.VERSION;
import static org.glovearm.client.deb.DebianPackage.java;
import static org.glovearm.client.deb.DebianPackage.run;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client's Debian package, as `package` built it: it uses Debian's OpenCV and ships none of its
 * own, and the unpacked client finds that OpenCV through the package's symlink, as it will on the Pi.
 */
class ClientPackageIT {
    @TempDir
    Path tmp;

    @Test
    void theClientPackageDependsOnDebiansOpenCvAndShipsNoneOfItsOwn() throws Exception {
        DebianPackage deb = new DebianPackage("glovearm.deb");
        String info = deb.info();
        assertTrue(info.contains("Package: glovearm-client"), info);
        assertTrue(info.contains("Version: " + VERSION), info);
        assertTrue(info.contains("Architecture: all"), info);
        assertTrue(info.matches("(?s).*Depends: [^\n]*libopencv-java \\(>= 4\\.6\\).*"), info);
        for (String script : List.of("postinst", "prerm", "postrm", "conffiles")) {
            assertTrue(info.contains(" " + script), "control has " + script + ": " + info);
        }

        String contents = deb.contents();
        assertTrue(contents.matches("(?s).*-rwxr-xr-x [^\n]* \\./usr/bin/glovearm-client\n.*"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/glovearm-client.jar"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/jSerialComm-"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/picocli-"), contents);
        // Relative, as policy 10.5 wants within /usr: it resolves in any root the package is installed into.
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/opencv-4.6.0.jar -> ../../java/opencv.jar"),
                contents);
        assertFalse(contents.matches("(?s).*-rw[^\n]*opencv[^\n]*\\.jar\n.*"), "no OpenCV jar of its own: " + contents);
        assertFalse(contents.contains(".so"), "no native library of its own: " + contents);
        assertTrue(contents.contains("./lib/systemd/system/glovearm-client.service"), contents);
        assertTrue(contents.contains("./etc/glovearm/client.properties"), contents);
        assertTrue(contents.contains("./usr/share/doc/glovearm-client/README.md"), contents);

        Path control = deb.control(tmp.resolve("control"));
        assertEquals("/etc/glovearm/client.properties", Files.readString(control.resolve("conffiles")).trim());
        String postinst = Files.readString(control.resolve("postinst"));
        assertTrue(postinst.contains("adduser glovearm \"$group\"") && postinst.contains("for group in video dialout"),
                postinst);
    }

    @Test
    void theClientUnitRunsAsAServiceUserInVideoAndDialoutAndTheUnpackedClientRuns() throws Exception {
        Path root = new DebianPackage("glovearm.deb").unpack(tmp.resolve("root"));
        String unit = Files.readString(root.resolve("lib/systemd/system/glovearm-client.service"));
        assertTrue(unit.contains("\nUser=glovearm\n"), unit);
        assertTrue(unit.contains("\nSupplementaryGroups=video dialout\n"), unit);
        assertTrue(unit.contains("ExecStart=/usr/bin/glovearm-client run --config /etc/glovearm/client.properties"), unit);
        assertTrue(unit.contains("-Xmx64m"), unit);
        DebianPackage.verifyUnit(root, "glovearm-client.service");

        String jar = root.resolve("usr/share/glovearm-client/glovearm-client.jar").toString();
        String version = run(java(), "-jar", jar, "--version");
        // One version everywhere: the package's, the jar's, the changelog's (the pom's, with ~ for -).
        assertTrue(version.startsWith("glovearm client " + VERSION.replace('~', '-') + "\n"), version);
        String changelog = run("sh", "-c", "zcat " + root.resolve("usr/share/doc/glovearm-client/changelog.gz"));
        assertTrue(changelog.startsWith("glovearm-client (" + VERSION + ") "), changelog);
        // doctor loads OpenCV through lib/opencv-4.6.0.jar -> ../../java/opencv.jar and /usr/lib/jni; the
        // dependency libopencv-java is this machine's, so its jar is linked into the unpacked root. It
        // exits non-zero here, as there is no camera on this machine.
        Files.createDirectories(root.resolve("usr/share/java"));
        Files.createSymbolicLink(root.resolve("usr/share/java/opencv.jar"), Path.of("/usr/share/java/opencv.jar"));
        String report = DebianPackage.output(java(), "-Djava.library.path=/usr/lib/jni", "-jar", jar, "doctor",
                "--config", root.resolve("etc/glovearm/client.properties").toString()).text();
        assertTrue(report.contains("ok    OpenCV native library found (OpenCV 4.6"), report);
        assertTrue(report.contains("FAIL  camera 0 cannot be opened"), "no camera on this machine: " + report);
    }
}
