// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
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
                "run", "--camera", "/dev/video-absent")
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

    /**
     * A file that is no video, and a doctor on a machine without a camera, print one plain line
     * each and none of OpenCV's native warnings, also with no OPENCV_LOG_LEVEL set (the bare jar).
     */
    @Test
    void noOpenCvNativeNoiseBuriesThePlainLine() throws Exception {
        Path random = dir.resolve("random.avi");
        byte[] bytes = new byte[20_000];
        new java.util.Random(17).nextBytes(bytes);
        Files.write(random, bytes);
        Path empty = Files.createFile(dir.resolve("empty.avi"));
        for (Path video : List.of(random, empty)) {
            String text = runToEnd("run", "--video", video.toString(), "--fast", "--quiet", "--warmup-frames", "0");
            assertEquals(1, text.lines().count(), text);
            assertTrue(text.startsWith("glovearm-client: video " + video + " is "), text);
        }
        String doctor = runToEnd("doctor", "--camera", "9");
        assertTrue(doctor.startsWith("ok    OpenCV native library found"), doctor);
        assertTrue(doctor.contains("FAIL  camera 9 cannot be opened: there is no /dev/video9"), doctor);
        assertFalse(doctor.contains("WARN") || doctor.contains("cap_"), doctor);
    }

    private String runToEnd(String... args) throws IOException, InterruptedException {
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        Path out = Files.createTempFile(dir, "client", ".out");
        List<String> command = new java.util.ArrayList<>(List.of(javaBin.toString(), "-Djava.library.path=/usr/lib/jni",
                "-cp", System.getProperty("java.class.path"), ClientMain.class.getName()));
        command.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(out.toFile());
        pb.environment().remove("OPENCV_LOG_LEVEL");
        Process p = pb.start();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "ended");
        return Files.readString(out, StandardCharsets.UTF_8);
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
