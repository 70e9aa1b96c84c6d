// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.SplittableRandom;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.bench.SyntheticFrames;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/** The default detector as a whole, on synthetic frames and on hostile ones. */
class RobustDetectorTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    @Test
    void tracksTheHandFrameAfterFrameAndDrawsFig2AtFrameSize() {
        List<Mat> frames = SyntheticFrames.circle(320, 240, 20);
        try (HandDetector d = Detectors.create(Detectors.DEFAULT)) {
            for (Mat f : frames) {
                HandDetection h = d.detect(f);
                assertEquals(TrackingStatus.OK, h.status());
                assertEquals(5, h.leds().size());
            }
            Mat fig2 = d.lastBinary();
            assertEquals(320, fig2.cols());
            assertEquals(240, fig2.rows());
            assertTrue(Core.countNonZero(fig2) > 5 * 5, "the LEDs are white in Fig. 2");
        } finally {
            SyntheticFrames.release(frames);
        }
    }

    /** Fingertips of an open hand as offsets from the palm, in units of its span (thumb..little). */
    private static final double[][] HAND = {{-0.95, -0.18}, {-0.42, -0.88}, {0.0, -1.0}, {0.38, -0.90}, {0.72, -0.66}};

    private static Mat handAt(double cx, double cy, boolean withStray) {
        TestImages img = new TestImages(640, 480).background(30, 40).noise(2, (long) cx);
        for (double[] o : HAND) {
            img.led(cx + 80 * o[0], cy + 80 * o[1], 4.5, 420);
        }
        if (withStray) {
            img.led(cx + 30, cy - 40, 4.5, 420);
        }
        return img.toMat();
    }

    @Test
    void aHandThatJumpsOutOfTheSearchWindowIsFoundInTheSameFrame() {
        Mat left = handAt(150, 300, false);
        Mat right = handAt(500, 200, false);
        try (HandDetector d = Detectors.create(Detectors.DEFAULT)) {
            assertEquals(TrackingStatus.OK, d.detect(left).status());
            assertEquals(TrackingStatus.OK, d.detect(left).status());
            HandDetection h = d.detect(right);
            assertEquals(TrackingStatus.OK, h.status());
            assertEquals(500 - 80 * 0.115, h.cxPx(), 0.1, "centre = middle of the LEDs' x extent");
        } finally {
            left.release();
            right.release();
        }
    }

    @Test
    void aStrayLightAmongTheFingersOfATrackedHandIsNotTakenForOne() {
        Mat clean = handAt(320, 300, false);
        Mat stray = handAt(320, 300, true);
        try (HandDetector d = Detectors.create(Detectors.DEFAULT)) {
            HandDetection before = d.detect(clean);
            HandDetection with = d.detect(stray);
            assertEquals(TrackingStatus.OK, with.status());
            assertEquals(before.cxPx(), with.cxPx(), 0.1);
            assertEquals(before.cyPx(), with.cyPx(), 0.1);
        } finally {
            clean.release();
            stray.release();
        }
    }

    @Test
    void aHandThatLeavesIsLostAndFoundAgain() {
        List<Mat> frames = SyntheticFrames.circle(320, 240, 3);
        Mat dark = new Mat(240, 320, CvType.CV_8UC1, new Scalar(20));
        try (HandDetector d = Detectors.create(Detectors.DEFAULT)) {
            assertEquals(TrackingStatus.OK, d.detect(frames.get(0)).status());
            HandDetection gone = d.detect(dark);
            assertEquals(TrackingStatus.LOST, gone.status());
            assertTrue(Double.isNaN(gone.cxPx()));
            assertEquals(TrackingStatus.OK, d.detect(frames.get(2)).status());
        } finally {
            SyntheticFrames.release(frames);
            dark.release();
        }
    }

    @Test
    void blackWhiteTinyAndNoiseFramesAreNoHand() {
        SplittableRandom r = new SplittableRandom(9);
        byte[] noise = new byte[320 * 240];
        for (int i = 0; i < noise.length; i++) {
            noise[i] = (byte) r.nextInt(256);
        }
        Mat noisy = new Mat(240, 320, CvType.CV_8UC1);
        noisy.put(0, 0, noise);
        List<Mat> hostile = List.of(new Mat(240, 320, CvType.CV_8UC1, new Scalar(0)),
                new Mat(240, 320, CvType.CV_8UC1, new Scalar(255)), new Mat(1, 1, CvType.CV_8UC1, new Scalar(255)),
                new Mat(3, 2, CvType.CV_8UC1, new Scalar(7)), noisy);
        try (HandDetector d = Detectors.create(Detectors.DEFAULT)) {
            for (Mat m : hostile) {
                HandDetection h = d.detect(m);
                assertEquals(TrackingStatus.LOST, h.status(), m.toString());
                assertTrue(h.leds().size() <= RobustDetector.MAX_CANDIDATES);
            }
        } finally {
            hostile.forEach(Mat::release);
        }
    }

    @Test
    void framesItCannotReadAreRejectedClearly() {
        Mat colour = new Mat(10, 10, CvType.CV_8UC3, new Scalar(0, 0, 0));
        Mat empty = new Mat();
        try (HandDetector robust = Detectors.create(Detectors.DEFAULT);
             HandDetector paper = Detectors.create(Detectors.PAPER)) {
            for (HandDetector d : List.of(robust, paper)) {
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> d.detect(colour));
                assertTrue(e.getMessage().contains("CV_8UC1"), e.getMessage());
                assertThrows(IllegalArgumentException.class, () -> d.detect(empty));
            }
        } finally {
            colour.release();
            empty.release();
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Detectors.create("hough"));
        assertTrue(e.getMessage().contains("robust"), e.getMessage());
    }
}
