// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.glovearm.client.TestVideos;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Rect;

/** The Pi camera source against the stand-in rpicam-vid of the test tree, frame by frame. */
class RpicamSourceTest {
    @TempDir
    Path dir;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    private static Path standIn() {
        return RpicamFrames.standInDir().resolve("rpicam-vid");
    }

    @Test
    void paddedRowsGiveTheVideosGreyFramesExactly() throws IOException {
        Path video = dir.resolve("steps_300x240.avi");
        RpicamFrames.crop(TestVideos.video("steps_320x240"), new Rect(10, 0, 300, 240), video);
        assertEquals(320, new RpicamLayout(300, 240).yStrideBytes(), "a padded size");
        assertFramesEqual(video, 300, 240);
    }

    @Test
    void unpaddedRowsGiveTheCommittedVideosGreyFramesExactly() throws IOException {
        assertFramesEqual(TestVideos.video("steps_320x240"), 320, 240);
    }

    private void assertFramesEqual(Path video, int widthPx, int heightPx) throws IOException {
        Path frames = dir.resolve("frames.yuv");
        int n = RpicamFrames.write(video, frames);
        CameraSettings s = new CameraSettings("rpicam", widthPx, heightPx, 30, "", Double.NaN);
        Mat expected = new Mat();
        Mat got = new Mat();
        Mat diff = new Mat();
        try (VideoFileSource file = new VideoFileSource(video);
             RpicamSource cam = new RpicamSource(s, new FakeClock(), standIn(),
                     RpicamFrames.standInEnv(frames, dir.resolve("starts.log")))) {
            assertEquals(widthPx, cam.widthPx());
            for (int i = 0; i < n; i++) {
                assertTrue(file.read(expected));
                assertTrue(cam.read(got));
                assertEquals(widthPx, got.cols());
                assertEquals(heightPx, got.rows());
                Core.absdiff(expected, got, diff);
                assertEquals(0, Core.countNonZero(diff), "frame " + i + " differs");
            }
        } finally {
            expected.release();
            got.release();
            diff.release();
        }
    }

    @Test
    void theCommandAsksForRawYuvOnStdoutAtTheSizeAndRateWithShutterAndGainWhenSet() {
        List<String> plain = RpicamSource.command(Path.of("/usr/bin/rpicam-vid"),
                new CameraSettings("rpicam", 640, 480, 30, "MJPG", Double.NaN));
        assertEquals(List.of("/usr/bin/rpicam-vid", "--codec", "yuv420", "--output", "-", "--timeout", "0",
                "--nopreview", "--flush", "--camera", "0", "--width", "640", "--height", "480", "--framerate", "30"), plain);
        List<String> manual = RpicamSource.command(Path.of("rpicam-vid"),
                new CameraSettings("rpicam:1", 640, 480, 29.97, "", 8000, 2.5));
        assertTrue(String.join(" ", manual).endsWith("--camera 1 --width 640 --height 480 --framerate 29.97"
                + " --shutter 8000 --gain 2.5"), manual.toString());
    }

    @Test
    void theToolIsFoundOnPathUnderEitherName() throws IOException {
        assertEquals(Optional.of(standIn()), RpicamSource.findTool("/nonexistent:" + RpicamFrames.standInDir()));
        Path old = Files.createDirectories(dir.resolve("old"));
        Path legacy = Files.writeString(old.resolve("libcamera-vid"), "#!/bin/sh\n");
        legacy.toFile().setExecutable(true);
        assertEquals(Optional.of(legacy), RpicamSource.findTool(old.toString()));
        assertEquals(Optional.empty(), RpicamSource.findTool(dir.toString()));
    }

    @Test
    void aToolThatDiesIsAnErrorWithItsExitStatusAndLastWords() throws IOException {
        Path frames = dir.resolve("frames.yuv");
        RpicamFrames.write(TestVideos.video("steps_320x240"), frames);
        int frameBytes = new RpicamLayout(320, 240).frameBytes();
        Map<String, String> env = new HashMap<>(RpicamFrames.standInEnv(frames, dir.resolve("starts.log")));
        env.put("GLOVEARM_STANDIN_DIE_AFTER_BYTES", Integer.toString(frameBytes * 2 + 1000));
        CameraSettings s = new CameraSettings("rpicam", 320, 240, 30, "", Double.NaN);
        Mat gray = new Mat();
        try (RpicamSource cam = new RpicamSource(s, new FakeClock(), standIn(), env)) {
            assertTrue(cam.read(gray));
            assertTrue(cam.read(gray));
            IOException e = assertThrows(IOException.class, () -> cam.read(gray));
            assertTrue(e.getMessage().contains("exit status 1, 1000 of a frame's " + frameBytes + " bytes read"),
                    e.getMessage());
            assertTrue(e.getMessage().contains("stand-in camera unplugged"), e.getMessage());
        } finally {
            gray.release();
        }
    }

    @Test
    void aSizeTheToolRefusesIsAnErrorNamingWhy() throws IOException {
        Path frames = dir.resolve("frames.yuv");
        RpicamFrames.write(TestVideos.video("steps_320x240"), frames);
        // 322x242 frames (384-byte rows) do not divide the file of 320x240 ones.
        CameraSettings s = new CameraSettings("rpicam", 322, 242, 30, "", Double.NaN);
        try (RpicamSource cam = new RpicamSource(s, new FakeClock(), standIn(),
                RpicamFrames.standInEnv(frames, dir.resolve("starts.log")))) {
            IOException e = assertThrows(IOException.class, () -> cam.read(new Mat()));
            assertTrue(e.getMessage().contains("exit status 255"), e.getMessage());
            assertTrue(e.getMessage().contains("is not whole 322x242 frames"), e.getMessage());
        }
    }

    @Test
    void closeEndsAndReapsTheTool() throws Exception {
        Path frames = dir.resolve("frames.yuv");
        RpicamFrames.write(TestVideos.video("steps_320x240"), frames);
        Path log = dir.resolve("starts.log");
        CameraSettings s = new CameraSettings("rpicam", 320, 240, 30, "", Double.NaN);
        RpicamSource cam = new RpicamSource(s, new FakeClock(), standIn(), RpicamFrames.standInEnv(frames, log));
        Mat gray = new Mat();
        for (int i = 0; i < 70; i++) { // past the recording: the stand-in goes on like a camera
            assertTrue(cam.read(gray));
        }
        long pid = Long.parseLong(Files.readString(log).split(" ")[0]);
        assertTrue(ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false));
        cam.close();
        gray.release();
        assertFalse(ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false), "rpicam-vid " + pid + " left running");
    }
}
