// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.testing.ScriptedSource;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

class CaptureSourcesTest {
    private static final Path VIDEO = Path.of(System.getProperty("glovearm.repo.root", "..")).resolve(
            "test-videos/steps_320x240.avi");

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    @Test
    void aMissingCameraPathIsAPlainErrorNamingIt() {
        CameraSettings s = new CameraSettings("/dev/video-absent", 640, 480, 30, "MJPG", Double.NaN);
        IOException e = assertThrows(IOException.class, () -> new WebcamSource(s, new FakeClock()));
        assertTrue(e.getMessage().contains("/dev/video-absent does not exist"), e.getMessage());
    }

    @Test
    void aCameraIndexWithNoDeviceCannotBeOpened() {
        CameraSettings s = new CameraSettings("63", 640, 480, 30, "", Double.NaN);
        FrameSourceFactory f = WebcamSource.factory(s, new FakeClock());
        assertTrue(f.live());
        IOException e = assertThrows(IOException.class, f::open);
        assertTrue(e.getMessage().contains("camera 63 cannot be opened"), e.getMessage());
    }

    @Test
    void anEmptyOrNonVideoFileIsRefusedBeforeOpenCvSeesIt(@org.junit.jupiter.api.io.TempDir Path dir)
            throws IOException {
        Path empty = java.nio.file.Files.createFile(dir.resolve("empty.avi"));
        IOException e = assertThrows(IOException.class, () -> new VideoFileSource(empty));
        assertEquals("video " + empty + " is empty (0 bytes)", e.getMessage());
        Path text = java.nio.file.Files.writeString(dir.resolve("notes.avi"), "frame,t_ms\n1,0\n");
        e = assertThrows(IOException.class, () -> new VideoFileSource(text));
        assertTrue(e.getMessage().startsWith("video " + text + " is not a video file"), e.getMessage());
        assertEquals("AVI", VideoFileSource.container(java.nio.file.Files.readAllBytes(VIDEO)));
        assertEquals("MP4/MOV", VideoFileSource.container(new byte[] {0, 0, 0, 0x20, 'f', 't', 'y', 'p', 'i'}));
        assertEquals(null, VideoFileSource.container(new byte[] {'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'A', 'V', 'E'}));
    }

    @Test
    void pacedReplayWaitsOnlyForWhatIsLeftOfEachFramesSlot() throws IOException {
        FakeClock clock = new FakeClock();
        Mat gray = new Mat();
        try (PacedSource paced = new PacedSource(new ScriptedSource(4, false, 25), clock)) {
            while (paced.read(gray)) {
                clock.advanceMs(10); // processing takes 10 ms of the 40 ms period
            }
        } finally {
            gray.release();
        }
        // Frames 2..4 and the end of the recording each wait out their 40 ms slot less the 10 ms spent.
        assertEquals(java.util.List.of(30L, 30L, 30L, 30L), clock.sleepsMs());
    }

    @Test
    void aRecordingIsReadWholeThroughItsFactory() throws IOException {
        FrameSourceFactory f = VideoFileSource.factory(VIDEO, false, new FakeClock());
        assertFalse(f.live());
        Mat gray = new Mat();
        long n = 0;
        try (FrameSource s = f.open()) {
            while (s.read(gray)) {
                n++;
            }
            assertEquals(s.frameCount(), n);
            assertEquals(320, gray.cols());
            assertEquals(1, gray.channels());
        } finally {
            gray.release();
        }
    }
}
