// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.glovearm.client.deb.DebianPackage.VERSION;
import static org.glovearm.client.deb.DebianPackage.java;
import static org.glovearm.client.deb.DebianPackage.run;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The server's Debian package, as the server module's `package` built it (the reactor builds the
 * server before the client): metadata, files, scripts, unit, and it runs.
 */
class ServerPackageIT {
    @TempDir
    Path tmp;

    @Test
    void theServerPackageAndUnitAreComplete() throws Exception {
        DebianPackage deb = new DebianPackage("glovearm.server.deb");
        String info = deb.info();
        assertTrue(info.contains("Package: glovearm-server"), info);
        assertTrue(info.contains("Version: " + VERSION), info);
        String contents = deb.contents();
        assertTrue(contents.contains("./usr/share/glovearm-server/glovearm-server.jar"), contents);
        assertTrue(contents.contains("./usr/share/glovearm-server/lib/picocli-"), contents);
        assertTrue(contents.matches("(?s).*-rwxr-xr-x [^\n]* \\./usr/bin/glovearm-server\n.*"), contents);
        assertTrue(contents.contains("./usr/share/doc/glovearm-server/README.md"), contents);
        Path control = deb.control(tmp.resolve("control"));
        assertEquals("/etc/glovearm/server.properties", Files.readString(control.resolve("conffiles")).trim());

        Path root = deb.unpack(tmp.resolve("root"));
        String unit = Files.readString(root.resolve("lib/systemd/system/glovearm-server.service"));
        assertTrue(unit.contains("\nUser=glovearm-server\n") && unit.contains("StateDirectory=glovearm-server"), unit);
        DebianPackage.verifyUnit(root, "glovearm-server.service");
        String help = run(java(), "-jar", root.resolve("usr/share/glovearm-server/glovearm-server.jar").toString(),
                "--help");
        assertTrue(help.contains("--data-dir"), help);
        String version = run(java(), "-jar", root.resolve("usr/share/glovearm-server/glovearm-server.jar").toString(),
                "--version");
        assertEquals("glovearm server " + VERSION.replace('~', '-') + "\n", version);
    }
}
