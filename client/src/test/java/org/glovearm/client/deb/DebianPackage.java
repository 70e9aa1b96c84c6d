// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * A .deb the build made, looked at with Debian's own tools. Paths and version come from failsafe
 * (client/pom.xml): {@code glovearm.deb} is the client's package, {@code glovearm.server.deb} the
 * server's, which the reactor builds before the client. Both packages are checked here so this
 * helper exists once.
 */
final class DebianPackage {
    static final String VERSION = System.getProperty("glovearm.deb.version", "0.1.0~SNAPSHOT");
    final Path file;

    /** The package named by system property {@code property}. */
    DebianPackage(String property) {
        file = Path.of(System.getProperty(property, "target/missing.deb"));
        assertTrue(Files.isRegularFile(file), "package " + file + " was built");
    }

    String info() throws IOException, InterruptedException {
        return run("dpkg-deb", "-I", file.toString());
    }

    String contents() throws IOException, InterruptedException {
        return run("dpkg-deb", "-c", file.toString());
    }

    /** The control files, after checking each maintainer script is executable POSIX sh. */
    Path control(Path dir) throws IOException, InterruptedException {
        run("dpkg-deb", "-e", file.toString(), dir.toString());
        for (String script : List.of("postinst", "prerm", "postrm")) {
            Path p = dir.resolve(script);
            assertTrue(Files.isExecutable(p), script + " is executable");
            assertTrue(Files.readString(p).startsWith("#!/bin/sh\n"), script);
            run("sh", "-n", p.toString());
        }
        return dir;
    }

    Path unpack(Path dir) throws IOException, InterruptedException {
        run("dpkg-deb", "-x", file.toString(), dir.toString());
        return dir;
    }

    /**
     * systemd's own check of an unpacked unit, its ExecStart pointed at the unpacked launcher (verify
     * checks that the program exists). Lines not naming the unit are about this machine (no systemd
     * running), not the unit, and are ignored.
     */
    static void verifyUnit(Path root, String unit) throws IOException, InterruptedException {
        String text = Files.readString(root.resolve("lib/systemd/system/" + unit));
        Path checked = root.resolve(unit);
        Files.writeString(checked, text.replace("ExecStart=/usr/bin/", "ExecStart=" + root + "/usr/bin/"));
        String out = output("systemd-analyze", "verify", checked.toString()).text();
        assertEquals(List.of(), out.lines().filter(line -> line.contains(unit)).toList(), out);
    }

    /** Runs a command to its end; returns its output, failing on a non-zero status. */
    static String run(String... command) throws IOException, InterruptedException {
        Output out = output(command);
        assertEquals(0, out.status(), String.join(" ", command) + ":\n" + out.text());
        return out.text();
    }

    record Output(int status, String text) {}

    /** Runs a command for 30 s at most, whatever its status. */
    static Output output(String... command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        try {
            assertTrue(p.waitFor(30, TimeUnit.SECONDS), String.join(" ", command) + " did not finish");
            return new Output(p.exitValue(), new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
        } finally {
            p.destroyForcibly();
        }
    }

    static String java() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }
}
