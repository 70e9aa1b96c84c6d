// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.TestVideos;
import org.glovearm.client.capture.RpicamFrames;
import org.glovearm.client.capture.RpicamLayout;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Rect;

/**
 * {@code run --camera rpicam} as a user starts it, in a JVM of its own with the stand-in rpicam-vid
 * first on PATH: its trace is the {@code --video} trace of the same frames (LED count and status
 * exact, centre within 0.05 px; the angles differ, as camera frames are timed by the clock), and
 * when the tool dies mid-run the arm holds and the camera comes back.
 */
class RpicamRunTest {
    private static final double CENTRE_TOLERANCE_PX = 0.05;

    @TempDir
    Path dir;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    @Test
    void aPaddedSizeGivesTheTraceOfTheReplay() throws Exception {
        Path video = dir.resolve("steps_300x240.avi");
        RpicamFrames.crop(TestVideos.video("steps_320x240"), new Rect(10, 0, 300, 240), video);
        assertTrue(new RpicamLayout(300, 240).padded());
        assertSameTrace(video, 300, 240);
    }

    @Test
    void aCommittedVideoThroughThePiCameraGivesItsReplayTrace() throws Exception {
        assertSameTrace(TestVideos.video("circle_640x480_ambient"), 640, 480);
    }

    private void assertSameTrace(Path video, int widthPx, int heightPx) throws Exception {
        Path frames = dir.resolve("frames.yuv");
        int n = RpicamFrames.write(video, frames);
        Path replayTrace = dir.resolve("replay.csv");
        Process replay = client(List.of("run", "--video", video.toString(), "--fast", "--trace", replayTrace.toString()),
                Map.of(), dir.resolve("replay.out"));
        assertTrue(replay.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, replay.exitValue(), Files.readString(dir.resolve("replay.out")));

        Path camTrace = dir.resolve("camera.csv");
        Path out = dir.resolve("camera.out");
        Process cam = client(List.of("run", "--camera", "rpicam", "--width", Integer.toString(widthPx), "--height",
                Integer.toString(heightPx), "--trace", camTrace.toString()),
                RpicamFrames.standInEnv(frames, dir.resolve("starts.log")), out);
        try {
            awaitRows(camTrace, n, cam, out); // then it goes on, as a camera does: stopped by SIGTERM
        } finally {
            stop(cam, out);
        }
        List<String[]> expected = rows(replayTrace);
        List<String[]> got = rows(camTrace);
        assertEquals(n, expected.size());
        for (int i = 0; i < n; i++) {
            String where = "frame " + i + " of " + video.getFileName();
            assertEquals(expected.get(i)[2], got.get(i)[2], where + ": LED count");
            assertEquals(expected.get(i)[9], got.get(i)[9], where + ": status");
            assertCentre(expected.get(i)[3], got.get(i)[3], where + ": cx");
            assertCentre(expected.get(i)[4], got.get(i)[4], where + ": cy");
        }
    }

    @Test
    void theToolDyingMidRunHoldsTheArmAndTheCameraComesBack() throws Exception {
        Path frames = dir.resolve("frames.yuv");
        int n = RpicamFrames.write(TestVideos.video("steps_320x240"), frames);
        int frameBytes = new RpicamLayout(320, 240).frameBytes();
        Path log = dir.resolve("starts.log");
        Path trace = dir.resolve("camera.csv");
        Path out = dir.resolve("camera.out");
        Map<String, String> env = new java.util.HashMap<>(RpicamFrames.standInEnv(frames, log));
        env.put("GLOVEARM_STANDIN_DIE_AFTER_BYTES", Integer.toString(frameBytes * 10 + frameBytes / 2));
        Process cam = client(List.of("run", "--camera", "rpicam", "--width", "320", "--height", "240",
                "--trace", trace.toString()), env, out);
        String text;
        try {
            awaitText(out, "is back", cam);
            awaitRows(trace, 10 + n, cam, out);
        } finally {
            text = stop(cam, out);
        }
        assertTrue(text.contains("rpicam-vid stopped delivering frames (exit status 1, " + frameBytes / 2
                + " of a frame's " + frameBytes + " bytes read): "), text);
        assertTrue(text.contains("stand-in camera unplugged ***; the arm holds, retrying in 200 ms"), text);
        List<String> starts = Files.readAllLines(log);
        assertEquals(2, starts.size(), "started again after it died: " + starts);
        for (String start : starts) {
            long pid = Long.parseLong(start.split(" ")[0]);
            assertFalse(ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false), "rpicam-vid " + pid + " left running");
        }
    }

    private static void assertCentre(String expected, String got, String where) {
        if (expected.isEmpty() || got.isEmpty()) {
            assertEquals(expected, got, where + " (hand lost in one only)");
            return;
        }
        assertEquals(Double.parseDouble(expected), Double.parseDouble(got), CENTRE_TOLERANCE_PX, where);
    }

    private Process client(List<String> args, Map<String, String> env, Path out) throws IOException {
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        List<String> cmd = new ArrayList<>(List.of(javaBin.toString(), "-Xmx64m", "-Djava.library.path=/usr/lib/jni",
                "-cp", System.getProperty("java.class.path"), ClientMain.class.getName()));
        cmd.addAll(args);
        cmd.addAll(List.of("--warmup-frames", "0", "--quiet"));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(out.toFile());
        pb.environment().putAll(env);
        pb.environment().put("PATH", RpicamFrames.standInDir() + ":" + System.getenv("PATH"));
        return pb.start();
    }

    /** SIGTERM, as systemd stops the service; returns the client's output. */
    private static String stop(Process p, Path out) throws Exception {
        p.destroy();
        boolean ended = p.waitFor(15, TimeUnit.SECONDS);
        String text = Files.readString(out, StandardCharsets.UTF_8);
        if (!ended) {
            p.destroyForcibly();
        }
        assertTrue(ended, "client did not stop on SIGTERM\n" + text);
        assertEquals(143, p.exitValue(), text);
        return text;
    }

    private static List<String[]> rows(Path trace) throws IOException {
        List<String> lines = Files.readAllLines(trace);
        return lines.subList(1, lines.size()).stream().map(l -> l.split(",", -1)).toList();
    }

    private static void awaitRows(Path trace, int rows, Process p, Path out) throws Exception {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (System.nanoTime() < deadlineNs) {
            if (Files.exists(trace) && Files.readAllLines(trace).size() > rows) {
                return;
            }
            if (!p.isAlive()) {
                throw new AssertionError("client exited: " + Files.readString(out));
            }
            Thread.sleep(100);
        }
        throw new AssertionError("fewer than " + rows + " trace rows in 60 s: " + Files.readString(out));
    }

    private static void awaitText(Path out, String text, Process p) throws Exception {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (System.nanoTime() < deadlineNs) {
            if (Files.readString(out, StandardCharsets.UTF_8).contains(text)) {
                return;
            }
            if (!p.isAlive()) {
                throw new AssertionError("client exited: " + Files.readString(out));
            }
            Thread.sleep(100);
        }
        throw new AssertionError("no '" + text + "' in 60 s: " + Files.readString(out));
    }
}
