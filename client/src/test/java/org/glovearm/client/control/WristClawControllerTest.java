// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import org.glovearm.client.base.TrackingStatus;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import java.util.SplittableRandom;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

class WristClawControllerTest {
    private static final long FRAME_MS = 33;

    private static WristClawController controller() {
        return WristClawController.withDefaults(FuzzyArmController.withDefaults());
    }

    private static HandSample at(long tMs, double rollDeg, double grip) {
        return new HandSample(tMs, TrackingStatus.OK, 0, 0, 0, rollDeg, grip);
    }

    /** The grip at which the shipped rules' claw output crosses the closing point (bisection). */
    static double closingGrip() {
        FuzzySystem rules = Fcl.loadWristClaw();
        double closed = rules.evaluate(0, 0).get(1).getAsDouble();
        double open = rules.evaluate(0, 2).get(1).getAsDouble();
        double closeAt = (closed + open) / 2 - WristClawController.CLAW_BAND_FRACTION * (open - closed) / 2;
        double lo = 0;
        double hi = 2;
        for (int i = 0; i < 60; i++) {
            double mid = (lo + hi) / 2;
            if (rules.evaluate(0, mid).get(1).getAsDouble() <= closeAt) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    @Test
    void theFirstFrameCentresEveryJointAndOpensTheClaw() {
        WristClawController c = controller();
        assertEquals(Optional.of(new ArmCommand(90, 90, 90, 90, 90)), c.update(at(0, 0, 1)));
    }

    @Test
    void aSteadyGripAndRollSendNoChangeAtAll() {
        WristClawController c = controller();
        SplittableRandom noise = new SplittableRandom(3);
        c.update(at(0, 0, 1));
        int changes = 0;
        for (int k = 1; k < 900; k++) {
            // 0.3 deg and 0.01 of grip RMS: the measurement noise of the committed videos, doubled.
            if (c.update(at(k * FRAME_MS, 0.3 * noise.nextGaussian(), 1 + 0.01 * noise.nextGaussian())).isPresent()) {
                changes++;
            }
        }
        assertEquals(0, changes);
        // Also at a steady pinch: it closes once, and then nothing.
        changes = 0;
        for (int k = 900; k < 1800; k++) {
            if (c.update(at(k * FRAME_MS, 0.3 * noise.nextGaussian(), 0.35 + 0.01 * noise.nextGaussian())).isPresent()) {
                changes++;
            }
        }
        assertEquals(1, changes);
        assertEquals(30, c.clawDeg(), 0);
    }

    @Test
    void aPinchClosesTheClawWithin100MsOfCrossingTheThreshold() {
        double threshold = closingGrip();
        assertTrue(threshold > 0.55 && threshold < 0.75, "threshold " + threshold);
        for (double pinchS : new double[] {0.1, 0.3, 1.0, 3.0}) {
            WristClawController c = controller();
            long crossedMs = -1;
            long closedMs = -1;
            for (int k = 0; k < 300 && closedMs < 0; k++) {
                long t = k * FRAME_MS;
                double s = Math.max(0, Math.min(1, (t / 1000.0 - 0.5) / pinchS));
                double grip = 1 - 0.7 * s;
                if (crossedMs < 0 && grip <= threshold) {
                    crossedMs = t;
                }
                Optional<ArmCommand> sent = c.update(at(t, 0, grip));
                if (sent.isPresent() && sent.get().gDeg() == 30) {
                    closedMs = t;
                }
            }
            assertTrue(crossedMs >= 0 && closedMs >= 0, "pinch over " + pinchS + " s never closed");
            assertTrue(closedMs - crossedMs <= 100, "pinch over " + pinchS + " s: closed " + (closedMs - crossedMs)
                    + " ms after crossing the threshold");
        }
    }

    @Test
    void aGripHoveringAtTheThresholdDoesNotChatter() {
        double threshold = closingGrip();
        WristClawController c = controller();
        SplittableRandom noise = new SplittableRandom(11);
        int clawChanges = 0;
        int lastClaw = 90;
        for (int k = 0; k < 1800; k++) {
            // A minute hovering: noise of 0.02 and a slow 0.03 wander about the threshold itself.
            double grip = threshold + 0.03 * Math.sin(2 * Math.PI * k / 300.0) + 0.02 * noise.nextGaussian();
            Optional<ArmCommand> sent = c.update(at(k * FRAME_MS, 0, grip));
            if (sent.isPresent() && sent.get().gDeg() != lastClaw) {
                clawChanges++;
                lastClaw = sent.get().gDeg();
            }
        }
        assertTrue(clawChanges <= 1, clawChanges + " claw changes in a minute of hovering");
    }

    @Test
    void theWristFollowsTheRollThroughTheRulesAndItsRateLimit() {
        WristClawController c = controller();
        FuzzySystem rules = Fcl.loadWristClaw();
        c.update(at(0, 0, 1));
        double previous = 90;
        for (int k = 1; k < 120; k++) {
            // A step of the roll: the wrist moves at most at the rate limit (the smoothing stage's
            // tremor filter overshoots a step briefly, docs/benchmarks.md, so not monotonically).
            c.update(at(k * FRAME_MS, 40, 1));
            double step = c.wristDeg() - previous;
            assertTrue(Math.abs(step) <= 300 * FRAME_MS / 1000.0 + 1e-9, "step " + step);
            previous = c.wristDeg();
        }
        assertEquals(rules.evaluate(40, 1).get(0).getAsDouble(), c.wristDeg(), 0.5);
        assertTrue(c.wristDeg() > 120);
        c.update(at(120 * FRAME_MS, -150, 1));
        for (int k = 121; k < 240; k++) {
            c.update(at(k * FRAME_MS, -150, 1));
        }
        assertEquals(0, c.wristDeg(), 0.5);
    }

    @Test
    void noRollOrGripHoldsTheWristAndTheClawWhileTheJointsMoveOn() {
        WristClawController c = controller();
        c.update(at(0, 0, 1));
        for (int k = 1; k < 60; k++) {
            c.update(at(k * FRAME_MS, 30, 0.3));
        }
        ArmCommand held = c.update(at(60 * FRAME_MS, 30, 0.3)).orElse(null);
        int wrist = (int) Math.round(c.wristDeg());
        Optional<ArmCommand> moved = Optional.empty();
        for (int k = 61; k < 90; k++) {
            Optional<ArmCommand> o = c.update(new HandSample(k * FRAME_MS, TrackingStatus.OK, 0.3, 0, 0));
            moved = o.isPresent() ? o : moved;
        }
        assertTrue(moved.isPresent(), "the base moved on");
        assertEquals(30, moved.get().gDeg());
        assertEquals(wrist, moved.get().wDeg(), 1);
        assertFalse(c.update(HandSample.lost(90 * FRAME_MS)).isPresent());
        assertTrue(held == null || held.setsWristAndClaw());
    }

    @Test
    void recentreOpensTheClaw() {
        WristClawController c = controller();
        c.update(at(0, 0, 1));
        for (int k = 1; k < 30; k++) {
            c.update(at(k * FRAME_MS, 0, 0.3));
        }
        assertEquals(30, c.clawDeg(), 0);
        c.recentre();
        assertEquals(90, c.clawDeg(), 0);
    }

    @Test
    void afterRecentreAGripInsideTheClawsBandLeavesItOpenAsAtTheStart() {
        // recentre() opens the claw's hysteresis too, not only the angle it reports: a grip just
        // past the closing point, inside the band, keeps a closed claw closed but leaves the
        // claw open after a recentre.
        double inBand = closingGrip() + 0.01;
        WristClawController kept = controller();
        WristClawController recentred = controller();
        for (WristClawController c : new WristClawController[] {kept, recentred}) {
            c.update(at(0, 0, 1));
            for (int k = 1; k < 30; k++) {
                c.update(at(k * FRAME_MS, 0, 0.3));
            }
            assertEquals(30, c.clawDeg(), 0);
        }
        recentred.recentre();
        for (int k = 30; k < 60; k++) {
            kept.update(at(k * FRAME_MS, 0, inBand));
            recentred.update(at(k * FRAME_MS, 0, inBand));
        }
        assertEquals(30, kept.clawDeg(), 0, "inside the band a closed claw stays closed");
        assertEquals(90, recentred.clawDeg(), 0, "after recentre the same grip leaves it open");
    }

    @Test
    void aRuleFileWithoutTheWristAndClawVariablesIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new WristClawController(FuzzyArmController.withDefaults(), Fcl.loadDefault(),
                        ControllerTuning.defaults()));
        assertTrue(e.getMessage().contains("rollDeg"), e.getMessage());
    }

    @Test
    void clawHysteresisSwitchesOnlyPastItsBand() {
        ClawHysteresis h = new ClawHysteresis(30, 90, 0.3);
        assertEquals(90, h.decide(60), 0);
        assertEquals(90, h.decide(52), 0);
        assertEquals(30, h.decide(51), 0);
        assertEquals(30, h.decide(68), 0);
        assertEquals(90, h.decide(69), 0);
        ClawHysteresis reversed = new ClawHysteresis(150, 90, 0.3);
        assertEquals(90, reversed.decide(128), 0);
        assertEquals(150, reversed.decide(129), 0);
        assertEquals(150, reversed.decide(112), 0);
        assertEquals(90, reversed.decide(111), 0);
        assertThrows(IllegalArgumentException.class, () -> new ClawHysteresis(30, 30, 0.3));
        assertThrows(IllegalArgumentException.class, () -> new ClawHysteresis(30, 90, 1));
    }
}
