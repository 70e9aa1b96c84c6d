// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import org.glovearm.client.opencv.OpenCv;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.TestVideos;
import org.glovearm.client.bench.Accuracy;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.base.TrackingStatus;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

/**
 * Issue 15, "a hand that turns away": on the committed video where the LEDs' radii spread to 3x
 * past a stray light of similar size, every frame (all show five LEDs) is a full hand, the centre
 * stays within 0.25 px RMS, and the stray light never makes a hand.
 */
class TurnAwayTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    @Test
    void everyFrameOfAHandTurningAwayIsAFullHand() throws IOException {
        Path avi = TestVideos.video("turnaway_320x240_stray");
        int frames = 0;
        double widestRatio = 1;
        Mat gray = new Mat();
        try (VideoFileSource source = new VideoFileSource(avi); HandDetector detector = Detectors.create(Detectors.DEFAULT)) {
            for (; source.read(gray); frames++) {
                HandDetection d = detector.detect(gray);
                assertEquals(TrackingStatus.OK, d.status(), "frame " + frames);
                widestRatio = Math.max(widestRatio, radiusRatio(d.leds()));
            }
        } finally {
            gray.release();
        }
        assertEquals(60, frames);
        // The sizes really diverged beyond the 1.5x that picks a hand at first sight.
        assertTrue(widestRatio > 2.2, "largest over smallest LED radius seen: " + widestRatio);
        Accuracy.Score s = Accuracy.score(avi, Detectors.DEFAULT);
        assertEquals(0, s.falseHands(), s.toString());
        assertTrue(s.rmsPx() <= 0.25, s.toString());
    }

    private static double radiusRatio(List<LedSpot> leds) {
        double min = Double.POSITIVE_INFINITY;
        double max = 0;
        for (LedSpot s : leds) {
            min = Math.min(min, s.radiusPx());
            max = Math.max(max, s.radiusPx());
        }
        return max / min;
    }
}
