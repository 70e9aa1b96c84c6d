// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

/** The sub-pixel refinement of a LED centre: unbiased on gradients and noise, at every sub-pixel phase. */
class SubPixelCentreTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    private static double errorPx(double xPx, double yPx, double radiusPx, double gradientDn, double noiseDn, long seed) {
        Mat gray = new TestImages(80, 60).background(40, gradientDn).led(xPx, yPx, radiusPx, 420)
                .noise(noiseDn, seed).toMat();
        try {
            int r = (int) Math.ceil(radiusPx);
            // The box a threshold near the top would give: the disc's core.
            Blob core = new Blob((int) Math.round(xPx) - r + 1, (int) Math.round(yPx) - r + 1, 2 * r - 1, 2 * r - 1,
                    (int) (Math.PI * (radiusPx - 0.5) * (radiusPx - 0.5)));
            LedSpot s = new SubPixelCentre().refine(gray, core);
            return Math.hypot(s.xPx() - xPx, s.yPx() - yPx);
        } finally {
            gray.release();
        }
    }

    /** Saturation flattens the partly covered edge pixels, which leaves ~0.01 px of aliasing. */
    @Test
    void centreIsWithinTwoHundredthsOfAPixelOnACleanFrame() {
        for (double phase = 0; phase < 1; phase += 0.125) {
            assertTrue(errorPx(40 + phase, 30 - phase / 2, 4.5, 0, 0, 1) < 0.02, "phase " + phase);
        }
    }

    /**
     * An indoor gradient (0.15 DN/px, as 90 DN across a 640 px frame) and camera noise. Steeper
     * gradients do bias a saturated LED: its clipped top sits less far above the brighter side.
     */
    @Test
    void gradientAndNoiseAddNoMeasurableBias() {
        double worst = 0;
        for (int seed = 0; seed < 20; seed++) {
            worst = Math.max(worst, errorPx(40.3 + seed * 0.05, 29.8, 4.5, 12, 3, seed));
        }
        assertTrue(worst < 0.03, "worst error " + worst + " px");
    }

    @Test
    void tinyLedsOfARealCameraAreRefinedToo() {
        assertTrue(errorPx(40.4, 30.3, 1.4, 0, 1, 2) < 0.05);
    }

    @Test
    void aSpeckOfNoiseOrAFaintBumpIsNoLightSource() {
        Mat faint = new TestImages(40, 30).background(60, 0).led(20, 15, 3, 15).toMat();
        java.util.SplittableRandom r = new java.util.SplittableRandom(4);
        byte[] px = new byte[40 * 30];
        for (int i = 0; i < px.length; i++) {
            px[i] = (byte) r.nextInt(256);
        }
        Mat noise = new Mat(30, 40, org.opencv.core.CvType.CV_8UC1);
        noise.put(0, 0, px);
        try {
            assertEquals(null, new SubPixelCentre().refine(faint, new Blob(18, 13, 5, 5, 20)));
            assertEquals(null, new SubPixelCentre().refine(noise, new Blob(18, 13, 3, 3, 6)));
        } finally {
            faint.release();
            noise.release();
        }
    }

    @Test
    void aSpotAtTheFrameEdgeIsRefinedWithoutFailing() {
        Mat gray = new TestImages(40, 30).background(20, 0).led(0.5, 15.2, 3, 420).toMat();
        try {
            LedSpot s = new SubPixelCentre().refine(gray, new Blob(0, 13, 3, 5, 12));
            assertEquals(15.2, s.yPx(), 0.05);
            assertTrue(s.xPx() >= 0 && s.xPx() < 2, "x " + s.xPx());
        } finally {
            gray.release();
        }
    }

    @Test
    void medianBySelectionEqualsTheMedianOfTheSortedValues() {
        Random rnd = new Random(3);
        for (int trial = 0; trial < 2000; trial++) {
            int n = 1 + rnd.nextInt(90);
            double[] v = new double[n + rnd.nextInt(5)]; // longer than n, as the reused buffers are
            for (int i = 0; i < v.length; i++) {
                // few distinct values half the time: ties are the hard case for a partition
                v[i] = trial % 2 == 0 ? rnd.nextInt(4) : rnd.nextGaussian() * 10;
            }
            double[] sorted = Arrays.copyOf(v, n);
            Arrays.sort(sorted);
            double expected = n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
            assertEquals(expected, SubPixelCentre.median(v, n), 0, "n = " + n);
        }
    }
}
