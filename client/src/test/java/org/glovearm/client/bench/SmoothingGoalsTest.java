// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.glovearm.client.control.ControllerTuning;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.junit.jupiter.api.Test;

/**
 * The smoothing goals at typical noise, on the benchmark's simulated hand (deterministic:
 * seeded noise and simulated time, no wall clock), so a change of tuning or rules that breaks them
 * fails the build instead of only changing a table.
 */
class SmoothingGoalsTest {
    private final SmoothingBenchmark bench = new SmoothingBenchmark();

    @Test
    void controllerMeetsTheGoalsAtTypicalNoise() {
        SmoothingBenchmark.Row row = bench.measure(bench.controller(ControllerTuning.defaults(), false), Noise.TYPICAL);
        assertAll(
                () -> assertTrue(row.restJitterDeg() <= 0.10, "rest jitter " + row.restJitterDeg()),
                () -> assertEquals(0, row.restChangesPerS(), "command changes per second at rest"),
                () -> assertTrue(row.meanLagMs() <= 40, "mean lag " + row.meanLagMs()),
                () -> assertTrue(row.movingJitterDeg() <= 0.18, "moving jitter " + row.movingJitterDeg()),
                () -> assertTrue(row.overshootPct() <= 5, "overshoot " + row.overshootPct()));
    }

    @Test
    void sentCommandsStayWithinTheLagGoalAndNeverChangeAtRest() {
        SmoothingBenchmark.Row row = bench.measure(bench.controller(ControllerTuning.defaults(), true), Noise.TYPICAL);
        assertTrue(row.meanLagMs() <= 40, "mean lag of sent commands " + row.meanLagMs());
        assertEquals(0, row.restChangesPerS());
    }

    @Test
    void restJitterStaysUnderTheGoalAlongTheWholeMap() {
        for (double xNorm = 0.05; xNorm <= 0.36; xNorm += 0.01) {
            double jitter = bench.controllerRestJitterAt(ControllerTuning.defaults(), xNorm, Noise.TYPICAL);
            assertTrue(jitter <= 0.10, "rest jitter " + jitter + " at dxNorm " + xNorm);
        }
    }

    @Test
    void rawInputChattersSoTheBenchmarkCanTellMethodsApart() {
        SmoothingBenchmark.Row raw = bench.measure(bench.raw(), Noise.TYPICAL);
        assertTrue(raw.restJitterDeg() > 0.5 && raw.restChangesPerS() > 5, "raw " + raw);
    }
}
