package org.glovearm.packaging;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Inspects the two Debian packages the build made, with Debian's own tools (dpkg-deb, sh, and
 * systemd-analyze on the units), and runs the packaged programs from an unpacked tree: the client
 * must find Debian's OpenCV through the package's symlink, exactly as it will on the Pi.
 */
class DebianPackagesIT {
    private static final Path DIR = Path.of(System.getProperty("glovearm.packages.dir", "target"));
    private static final String VERSION = System.getProperty("glovearm.deb.version", "0.1.0~SNAPSHOT");

    @TempDir
    Path tmp;

    private static Path deb(String name) {
        Path p = DIR.resolve(name + "_" + VERSION + "_all.deb");
        assertTrue(Files.isRegularFile(p), "package " + p + " was built");
        return p;
    }

    /** Runs a command to its end (30 s at most); returns its output, failing on a non-zero status. */
    private static String run(String... command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String out;
        try {
            assertTrue(p.waitFor(30, TimeUnit.SECONDS), String.join(" ", command) + " did not finish");
            out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        } finally {
            p.destroyForcibly();
        }
        assertEquals(0, p.exitValue(), String.join(" ", command) + ":\n" + out);
        return out;
    }

    @Test
    void theClientPackageDependsOnDebiansOpenCvAndShipsNoneOfItsOwn() throws Exception {
        Path deb = deb("glovearm-client");
        String info = run("dpkg-deb", "-I", deb.toString());
        assertTrue(info.contains("Package: glovearm-client"), info);
        assertTrue(info.contains("Version: " + VERSION), info);
        assertTrue(info.contains("Architecture: all"), info);
        assertTrue(info.matches("(?s).*Depends: [^\n]*libopencv-java \\(>= 4\\.6\\).*"), info);
        for (String script : List.of("postinst", "prerm", "postrm", "conffiles")) {
            assertTrue(info.contains(" " + script), "control has " + script + ": " + info);
        }

        String contents = run("dpkg-deb", "-c", deb.toString());
        assertTrue(contents.matches("(?s).*-rwxr-xr-x [^\n]* \\./usr/bin/glovearm-client\n.*"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/glovearm-client.jar"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/jSerialComm-"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/picocli-"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-client/lib/opencv-4.6.0.jar -> /usr/share/java/opencv.jar"),
                contents);
        assertFalse(contents.matches("(?s).*-rw[^\n]*opencv[^\n]*\\.jar\n.*"), "no OpenCV jar of its own: " + contents);
        assertFalse(contents.contains(".so"), "no native library of its own: " + contents);
        assertTrue(contents.contains("./lib/systemd/system/glovearm-client.service"), contents);
        assertTrue(contents.contains("./etc/glovearm/client.properties"), contents);

        Path control = tmp.resolve("control");
        run("dpkg-deb", "-e", deb.toString(), control.toString());
        assertEquals("/etc/glovearm/client.properties", Files.readString(control.resolve("conffiles")).trim());
        checkScripts(control);
        String postinst = Files.readString(control.resolve("postinst"));
        assertTrue(postinst.contains("adduser glovearm \"$group\"") && postinst.contains("for group in video dialout"),
                postinst);
    }

    @Test
    void theClientUnitRunsAsAServiceUserInVideoAndDialoutAndTheUnpackedClientRuns() throws Exception {
        Path root = unpack(deb("glovearm-client"));
        String unit = Files.readString(root.resolve("lib/systemd/system/glovearm-client.service"));
        assertTrue(unit.contains("\nUser=glovearm\n"), unit);
        assertTrue(unit.contains("\nSupplementaryGroups=video dialout\n"), unit);
        assertTrue(unit.contains("ExecStart=/usr/bin/glovearm-client run --config /etc/glovearm/client.properties"), unit);
        assertTrue(unit.contains("-Xmx64m"), unit);
        verifyUnit(root, "glovearm-client.service");

        Path jar = root.resolve("usr/share/glovearm-client/glovearm-client.jar");
        String version = run(javaBin(), "-jar", jar.toString(), "--version");
        assertTrue(version.startsWith("glovearm client "), version);
        // doctor loads OpenCV through lib/opencv-4.6.0.jar -> /usr/share/java/opencv.jar and /usr/lib/jni.
        Process doctor = new ProcessBuilder(javaBin(), "-Djava.library.path=/usr/lib/jni", "-jar", jar.toString(),
                "doctor", "--config", root.resolve("etc/glovearm/client.properties").toString())
                .redirectErrorStream(true).start();
        assertTrue(doctor.waitFor(30, TimeUnit.SECONDS));
        String report = new String(doctor.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(report.contains("ok    OpenCV native library found (OpenCV 4.6"), report);
        assertTrue(report.contains("FAIL  camera 0 cannot be opened"), "no camera on this machine: " + report);
    }

    @Test
    void theServerPackageAndUnitAreComplete() throws Exception {
        Path deb = deb("glovearm-server");
        String info = run("dpkg-deb", "-I", deb.toString());
        assertTrue(info.contains("Package: glovearm-server"), info);
        String contents = run("dpkg-deb", "-c", deb.toString());
        assertTrue(contents.contains("./usr/share/glovearm-server/glovearm-server.jar"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-server/lib/picocli-"), contents);
        assertTrue(contents.matches("(?s).*-rwxr-xr-x [^\n]* \\./usr/bin/glovearm-server\n.*"), contents);
        Path control = tmp.resolve("server-control");
        run("dpkg-deb", "-e", deb.toString(), control.toString());
        assertEquals("/etc/default/glovearm-server", Files.readString(control.resolve("conffiles")).trim());
        checkScripts(control);

        Path root = unpack(deb);
        String unit = Files.readString(root.resolve("lib/systemd/system/glovearm-server.service"));
        assertTrue(unit.contains("\nUser=glovearm-server\n") && unit.contains("StateDirectory=glovearm-server"), unit);
        verifyUnit(root, "glovearm-server.service");
        String help = run(javaBin(), "-jar", root.resolve("usr/share/glovearm-server/glovearm-server.jar").toString(),
                "--help");
        assertTrue(help.contains("--data-dir"), help);
    }

    private Path unpack(Path deb) throws Exception {
        Path root = Files.createTempDirectory(tmp, "root");
        run("dpkg-deb", "-x", deb.toString(), root.toString());
        return root;
    }

    /** Every maintainer script is POSIX sh without syntax errors, and executable. */
    private static void checkScripts(Path control) throws Exception {
        for (String script : List.of("postinst", "prerm", "postrm")) {
            Path p = control.resolve(script);
            assertTrue(Files.isExecutable(p), script + " is executable");
            assertTrue(Files.readString(p).startsWith("#!/bin/sh\n"), script);
            run("sh", "-n", p.toString());
        }
    }

    /**
     * systemd's own check of a unit, against the unpacked tree so ExecStart's program is found.
     * Lines about this machine (no systemd running) are not the unit's fault and are ignored.
     */
    private static void verifyUnit(Path root, String unit) throws Exception {
        Path unitFile = root.resolve("lib/systemd/system/" + unit);
        String text = Files.readString(unitFile);
        Path checked = root.resolve(unit);
        // Point ExecStart at the unpacked launcher: verify checks that the program exists.
        Files.writeString(checked, text.replace("ExecStart=/usr/bin/", "ExecStart=" + root + "/usr/bin/"));
        Process p = new ProcessBuilder("systemd-analyze", "verify", checked.toString()).redirectErrorStream(true)
                .start();
        assertTrue(p.waitFor(30, TimeUnit.SECONDS));
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        List<String> complaints = new ArrayList<>();
        for (String line : out.split("\n")) {
            if (line.contains(unit)) {
                complaints.add(line);
            }
        }
        assertEquals(List.of(), complaints, out);
    }

    private static String javaBin() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }
}
