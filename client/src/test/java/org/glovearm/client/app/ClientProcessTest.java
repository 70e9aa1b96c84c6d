package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client as the service runs it, in a JVM of its own: without a camera it keeps retrying (it
 * does not exit, so systemd does not restart-loop it), and SIGTERM, systemd's stop, ends it within
 * a few seconds with its summary printed.
 */
class ClientProcessTest {
    @TempDir
    Path dir;

    @Test
    void withoutACameraTheClientWaitsAndStopsCleanlyOnSigterm() throws Exception {
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        Path out = dir.resolve("client.out");
        Process client = new ProcessBuilder(javaBin.toString(), "-Xmx64m", "-Djava.library.path=/usr/lib/jni",
                "-cp", System.getProperty("java.class.path"), ClientMain.class.getName(),
                "run", "--camera", "/dev/video-absent", "--quiet")
                .redirectErrorStream(true).redirectOutput(out.toFile()).start();
        try {
            awaitLine(out, "the arm holds, retrying in", client);
            assertTrue(client.isAlive(), "a missing camera is waited for, not a reason to exit");
            long stopNs = System.nanoTime();
            client.destroy(); // SIGTERM
            assertTrue(client.waitFor(10, TimeUnit.SECONDS), "stopped within 10 s (systemd's TimeoutStopSec)");
            long tookMs = (System.nanoTime() - stopNs) / 1_000_000;
            String text = Files.readString(out, StandardCharsets.UTF_8);
            assertEquals(143, client.exitValue(), "ended by SIGTERM, which systemd counts as a clean stop\n" + text);
            assertTrue(text.contains("-> STOPPED: stop requested"), text);
            assertTrue(text.contains("client: frames 0 "), "summary printed on the way out\n" + text);
            assertTrue(tookMs < 10_000, "took " + tookMs + " ms");
        } finally {
            client.destroyForcibly();
        }
    }

    private static void awaitLine(Path file, String text, Process p) throws IOException, InterruptedException {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (System.nanoTime() < deadlineNs) {
            if (Files.exists(file) && Files.readString(file, StandardCharsets.UTF_8).contains(text)) {
                return;
            }
            if (!p.isAlive()) {
                throw new AssertionError("client exited: " + Files.readString(file, StandardCharsets.UTF_8));
            }
            Thread.sleep(50);
        }
        throw new AssertionError("no '" + text + "' in 30 s: " + List.of(Files.readString(file)));
    }
}
