// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import org.glovearm.client.TestVideos;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

/** {@code --camera gst:PIPELINE} through OpenCV's GStreamer backend, with Debian's GStreamer plugins. */
class GstreamerSourceTest {
    private static final double CENTRE_TOLERANCE_PX = 0.05;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    private static CameraSettings gst(String pipeline) {
        return new CameraSettings("gst:" + pipeline, 640, 480, 30, "", Double.NaN);
    }

    @Test
    void aRecordingDecodedByGstreamerIsFoundAsTheReplayFindsIt() throws IOException {
        String video = TestVideos.video("steps_320x240").toString();
        CameraSettings s = gst("filesrc location=" + video + " ! decodebin ! videoconvert ! appsink");
        FrameSourceFactory f = Cameras.factory(s, new FakeClock());
        assertTrue(f.live());
        Mat expected = new Mat();
        Mat got = new Mat();
        int frames = 0;
        try (FrameSource pipeline = f.open();
             VideoFileSource replay = new VideoFileSource(TestVideos.video("steps_320x240"));
             HandDetector fromFile = Detectors.create(Detectors.DEFAULT);
             HandDetector fromGst = Detectors.create(Detectors.DEFAULT)) {
            assertEquals(320, pipeline.widthPx());
            assertEquals(240, pipeline.heightPx());
            while (replay.read(expected)) {
                assertTrue(pipeline.read(got));
                HandDetection a = fromFile.detect(expected);
                HandDetection b = fromGst.detect(got);
                assertEquals(a.status(), b.status(), "frame " + frames);
                assertEquals(a.leds().size(), b.leds().size(), "frame " + frames);
                if (!Double.isNaN(a.cxPx())) {
                    assertEquals(a.cxPx(), b.cxPx(), CENTRE_TOLERANCE_PX, "frame " + frames);
                    assertEquals(a.cyPx(), b.cyPx(), CENTRE_TOLERANCE_PX, "frame " + frames);
                }
                frames++;
            }
            // The pipeline is a camera to the client: at its end it has failed, and is retried.
            IOException e = assertThrows(IOException.class, () -> pipeline.read(got));
            assertTrue(e.getMessage().contains("stopped delivering frames"), e.getMessage());
        } finally {
            expected.release();
            got.release();
        }
        assertEquals(60, frames);
    }

    @Test
    void aGreyTestSourceIsTakenAsItIs() throws IOException {
        CameraSettings s = gst("videotestsrc num-buffers=5 ! video/x-raw,format=GRAY8,width=160,height=120 ! appsink");
        Mat gray = new Mat();
        try (FrameSource src = Cameras.factory(s, new FakeClock()).open()) {
            for (int i = 0; i < 5; i++) {
                assertTrue(src.read(gray));
                assertEquals(160, gray.cols());
                assertEquals(120, gray.rows());
                assertEquals(1, gray.channels());
            }
        } finally {
            gray.release();
        }
    }

    @Test
    void aPipelineThatCannotStartIsAPlainError() {
        CameraSettings s = gst("nosuchelement ! appsink");
        IOException e = assertThrows(IOException.class, () -> Cameras.factory(s, new FakeClock()).open());
        assertTrue(e.getMessage().contains("GStreamer pipeline cannot be started"), e.getMessage());
        assertTrue(e.getMessage().contains("nosuchelement"), e.getMessage());
    }

    @Test
    void aPipelineWithoutAppsinkIsRefusedBeforeItStarts() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> gst("videotestsrc ! autovideosink"));
        assertTrue(e.getMessage().contains("must end in appsink"), e.getMessage());
    }
}
