// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TemporalStagesTest {
    private static final double DT_S = 1 / 30.0;

    @Test
    void firPassesConstantsAndDelaysRampsByTheDesignedFrames() {
        TremorFir fir = new TremorFir(6, 0.8, 1000.0 / 30, 8, 12, 4);
        double sum = 0;
        double moment = 0;
        double[] taps = fir.taps();
        for (int k = 0; k < taps.length; k++) {
            sum += taps[k];
            moment += k * taps[k];
        }
        assertEquals(1, sum, 1e-9);
        assertEquals(0.8, moment, 1e-9);
        fir.reset(0);
        double out = 0;
        for (int k = 1; k <= 20; k++) {
            out = fir.filter(k);
        }
        assertEquals(20 - 0.8, out, 1e-9);
    }

    @Test
    void firCutsTheWholeTremorBandItWasDesignedFor() {
        // The design's point is the 8..12 Hz band: at least -16 dB across it and -20 dB at its
        // centre. A design that forgot the white sensor noise (lag-0 autocorrelation) passes 20%
        // at 10 Hz and half at 8 Hz.
        TremorFir fir = new TremorFir(6, 0.8, 1000.0 / 30, 8, 12, 4);
        for (double hz = 8; hz <= 12; hz += 0.5) {
            double gain = sineGain(fir, hz);
            assertTrue(gain < 0.15, hz + " Hz gain " + gain);
        }
        double centre = sineGain(fir, 10);
        assertTrue(centre < 0.1, "10 Hz gain " + centre);
        // ... while slow motion, what the arm must follow, passes: 1 Hz within 10%.
        assertEquals(1, sineGain(fir, 1), 0.1);
    }

    /** Peak output after the start-up transient for a unit sine at hz, sampled at 30 fps. */
    private static double sineGain(TremorFir fir, double hz) {
        fir.reset(0);
        double peak = 0;
        for (int k = 0; k < 300; k++) {
            double y = fir.filter(Math.sin(2 * Math.PI * hz * k * DT_S));
            if (k > 10) {
                peak = Math.max(peak, Math.abs(y));
            }
        }
        return peak;
    }

    @Test
    void oneEuroAtRestIsAFirstOrderLowPassWithItsCutoffsTimeConstant() {
        // beta 0: the cutoff stays at 1 Hz, tau = 1/(2 pi 1 Hz) = 0.159 s. A unit step then follows
        // 1 - exp(-t/tau) (within the sampling's discretisation error), at 30 and at 100 samples/s
        // alike: the filter works in seconds, not in samples.
        double tauS = 1 / (2 * Math.PI);
        for (double dtS : new double[] {1 / 30.0, 1 / 100.0}) {
            OneEuroFilter filter = new OneEuroFilter(1, 0, 1);
            filter.reset(0);
            for (int k = 1; k * dtS <= 1; k++) {
                double t = k * dtS;
                double out = filter.filter(1, dtS);
                assertEquals(1 - Math.exp(-t / tauS), out, 0.05, "t=" + t + " dt=" + dtS);
            }
        }
    }

    @Test
    void oneEuroResetForgetsTheValueAndTheSpeed() {
        OneEuroFilter filter = new OneEuroFilter(1, 100, 1);
        filter.reset(0);
        for (int k = 1; k <= 30; k++) {
            filter.filter(k * DT_S, DT_S);
        }
        assertTrue(filter.speed() > 0.5, "moving at 1/s: " + filter.speed());
        filter.reset(3);
        assertEquals(0, filter.speed(), 0);
        assertEquals(3, filter.filter(3, DT_S), 0, "held at the reset value: nothing to smooth");
    }

    @Test
    void firRefusesImpossibleDesigns() {
        assertThrows(IllegalArgumentException.class, () -> new TremorFir(1, 0, 33, 8, 12, 4));
        assertThrows(IllegalArgumentException.class, () -> new TremorFir(6, 6, 33, 8, 12, 4));
        assertThrows(IllegalArgumentException.class, () -> new TremorFir(6, 1, 33, 12, 8, 4));
    }

    @Test
    void oneEuroOpensWithSpeedAndSettlesAtRest() {
        OneEuroFilter slow = new OneEuroFilter(1, 0, 1);
        OneEuroFilter adaptive = new OneEuroFilter(1, 100, 1);
        slow.reset(0);
        adaptive.reset(0);
        double slowOut = 0;
        double adaptiveOut = 0;
        for (int k = 1; k <= 30; k++) {
            slowOut = slow.filter(0.5 * k * DT_S, DT_S);
            adaptiveOut = adaptive.filter(0.5 * k * DT_S, DT_S);
        }
        double truth = 0.5;
        assertTrue(truth - adaptiveOut < (truth - slowOut) / 2, "adaptive " + adaptiveOut + " slow " + slowOut);
        for (int k = 0; k < 300; k++) {
            adaptiveOut = adaptive.filter(0.5, DT_S);
        }
        assertEquals(0.5, adaptiveOut, 1e-6);
        assertThrows(IllegalArgumentException.class, () -> adaptive.filter(1, 0));
    }

    @Test
    void rateLimiterMovesNoFasterThanItsRate() {
        RateLimiter limiter = new RateLimiter(90);
        assertEquals(100, limiter.step(180, 300, 1000.0 / 30), 1e-9);
        assertEquals(95, limiter.step(95, 300, 1000.0 / 30), 1e-9);
    }

    @Test
    void quantiserIgnoresNoiseInsideItsBandAndFollowsRealMoves() {
        HysteresisQuantiser quantiser = new HysteresisQuantiser(1.0, 90);
        for (double v : new double[] {90.4, 90.6, 89.2, 90.9, 89.1}) {
            assertEquals(90, quantiser.quantise(v));
        }
        assertEquals(91, quantiser.quantise(91.0));
        assertEquals(93, quantiser.quantise(93.4));
        assertEquals(93, quantiser.quantise(92.1));
        assertThrows(IllegalArgumentException.class, () -> new HysteresisQuantiser(0.2, 90));
    }
}
