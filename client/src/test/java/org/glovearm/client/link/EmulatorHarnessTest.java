// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** build/sim/glovearm_sim as a user runs it from a shell (README), not as the tests' EmulatedBoard does. */
class EmulatorHarnessTest {
    @TempDir
    Path dir;

    private static String text(Path file) throws IOException {
        return Files.readString(file, StandardCharsets.UTF_8);
    }

    private Process start(ProcessBuilder.Redirect stdin, Path out) throws IOException {
        return new ProcessBuilder(EmulatedBoard.artefact("build/sim/glovearm_sim").toString(), "--link",
                dir.resolve("arm").toString(), EmulatedBoard.artefact(EmulatedBoard.FIRMWARE).toString())
                .redirectInput(stdin).redirectOutput(out.toFile()).redirectError(ProcessBuilder.Redirect.DISCARD)
                .start();
    }

    private static void awaitLine(Path out, String prefix, Process p) throws IOException, InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (text(out).lines().noneMatch(l -> l.startsWith(prefix))) {
            assertTrue(p.isAlive() && System.nanoTime() < deadline, "no '" + prefix + "' line: " + text(out));
            Thread.sleep(20);
        }
    }

    /** `glovearm_sim ... &` in a script gives it /dev/null as stdin: that is no reason to stop. */
    @Test
    void inTheBackgroundWithStdinFromDevNullItRunsUntilStopped() throws Exception {
        Path out = dir.resolve("sim.out");
        Process p = start(ProcessBuilder.Redirect.from(new File("/dev/null")), out);
        try {
            awaitLine(out, "link ", p);
            assertTrue(Files.isSymbolicLink(dir.resolve("arm")));
            Thread.sleep(1_500);
            assertTrue(p.isAlive(), "still running: " + text(out));
            p.destroy(); // SIGTERM
            assertTrue(p.waitFor(10, TimeUnit.SECONDS));
            assertEquals(0, p.exitValue());
            List<String> lines = text(out).lines().toList();
            assertTrue(lines.get(lines.size() - 1).matches("exit t_us=[0-9]+ reason=signal"), text(out));
        } finally {
            p.destroyForcibly();
        }
    }

    /** A parent that holds a pipe to its stdin still stops it by closing its end. */
    @Test
    void aPipeOnStdinThatClosesStopsIt() throws Exception {
        Path out = dir.resolve("sim.out");
        Process p = start(ProcessBuilder.Redirect.PIPE, out);
        try {
            awaitLine(out, "link ", p);
            p.getOutputStream().close();
            assertTrue(p.waitFor(10, TimeUnit.SECONDS), text(out));
            assertTrue(text(out).strip().endsWith("reason=stdin"), text(out));
        } finally {
            p.destroyForcibly();
        }
    }

    @Test
    void helpListsEveryFlagAndABadOneIsNamed() throws Exception {
        Path out = dir.resolve("help.out");
        Process help = new ProcessBuilder(EmulatedBoard.artefact("build/sim/glovearm_sim").toString(), "--help")
                .redirectErrorStream(true).redirectOutput(out.toFile()).start();
        assertTrue(help.waitFor(10, TimeUnit.SECONDS));
        assertEquals(0, help.exitValue(), text(out));
        for (String flag : List.of("--speed", "--catch-up-ms", "--link", "--eeprom", "--max-wall-s", "--ignore-stdin")) {
            assertTrue(text(out).contains("\n  " + flag + " "), flag + " in " + text(out));
        }
        Process bad = new ProcessBuilder(EmulatedBoard.artefact("build/sim/glovearm_sim").toString(), "--sped", "2")
                .redirectErrorStream(true).redirectOutput(out.toFile()).start();
        assertTrue(bad.waitFor(10, TimeUnit.SECONDS));
        assertEquals(2, bad.exitValue());
        assertTrue(text(out).startsWith("glovearm_sim: unknown option, missing value or second firmware: '--sped'"),
                text(out));
    }
}
