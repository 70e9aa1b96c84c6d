// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The warm-up's synthetic glove really goes through the whole per-frame path. */
class WarmUpTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    @Test
    void theDefaultDetectorFindsTheGloveOnEveryFrameThatShowsItAndTheControllerMoves() {
        for (int[] size : new int[][] {{320, 240}, {640, 480}, {1280, 720}}) {
            try (HandDetector detector = Detectors.create(Detectors.DEFAULT)) {
                WarmUp.Result r = WarmUp.run(detector, FuzzyArmController.withDefaults(), size[0], size[1], 100,
                        new FakeClock());
                assertEquals(100, r.frames());
                // frames 24, 49, 74, 99 are dark: lost, then the full search of the next frame
                assertEquals(96, r.handFrames(), size[0] + "x" + size[1]);
                assertTrue(r.commands() > 20, "the circling hand moves the arm: " + r.commands() + " commands");
            }
        }
    }

    @Test
    void thePaperDetectorRunsOnTheSameFrames() {
        try (HandDetector detector = Detectors.create(Detectors.PAPER)) {
            WarmUp.Result r = WarmUp.run(detector, FuzzyArmController.withDefaults(), 640, 480, 30, new FakeClock());
            assertTrue(r.handFrames() >= 25, r.handFrames() + " of 30");
        }
    }
}
