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
    void firRemovesMostOfATenHertzTremor() {
        TremorFir fir = new TremorFir(6, 0.8, 1000.0 / 30, 8, 12, 4);
        fir.reset(0);
        double peak = 0;
        for (int k = 0; k < 300; k++) {
            double y = fir.filter(Math.sin(2 * Math.PI * 10 * k * DT_S));
            if (k > 10) {
                peak = Math.max(peak, Math.abs(y));
            }
        }
        assertTrue(peak < 0.25, "10 Hz gain " + peak);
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
