// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import java.util.Random;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FclException;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Closed loop: a simulated hand drives the real controller at a fixed 30 fps into a simulated
 * servo that keeps the last command sent (what the arm does).
 */
class FuzzyArmControllerTest {
    private static final ControllerTuning TUNING = ControllerTuning.defaults();
    /** Most a command may move in one frame: the rate limit over the longest frame, plus rounding. */
    private static final double MAX_STEP_DEG = TUNING.rateLimitDegPerS() * 0.034 + 1;

    /** The servo end: holds the last command, checks every step. */
    private static final class SimulatedServo {
        ArmCommand angle = ArmCommand.CENTRE;
        int commandsSent;
        double maxStepDeg;

        void apply(Optional<ArmCommand> command) {
            command.ifPresent(c -> {
                maxStepDeg = Math.max(maxStepDeg, Math.abs(c.xDeg() - angle.xDeg()));
                maxStepDeg = Math.max(maxStepDeg, Math.abs(c.yDeg() - angle.yDeg()));
                maxStepDeg = Math.max(maxStepDeg, Math.abs(c.zDeg() - angle.zDeg()));
                angle = c;
                commandsSent++;
            });
        }
    }

    private final FuzzySystem rules = Fcl.loadDefault();
    private final FuzzyArmController controller = new FuzzyArmController(rules, TUNING);
    private final SimulatedServo servo = new SimulatedServo();
    private int frame;

    private void drive(int frames, double dxNorm, double dyNorm, double zNorm) {
        for (int i = 0; i < frames; i++, frame++) {
            servo.apply(controller.update(new HandSample(SyntheticHand.tMs(frame), TrackingStatus.OK, dxNorm, dyNorm, zNorm)));
        }
    }

    private double map(double dxNorm, int output) {
        return Math.max(0, Math.min(180, rules.evaluate(dxNorm, dxNorm).get(output).orElseThrow()));
    }

    @Test
    void convergesToTheMappedAnglesAndNeverStepsFasterThanTheRateLimit() {
        drive(60, 0.25, -0.25, 0.1);
        assertEquals(map(0.25, 0), servo.angle.xDeg(), 1.0);
        assertEquals(rules.evaluate(0, -0.25).get(1).getAsDouble(), servo.angle.yDeg(), 1.0);
        assertEquals(90 + TUNING.zGainDegPerNorm() * 0.1, servo.angle.zDeg(), 1.0);
        assertTrue(servo.maxStepDeg <= MAX_STEP_DEG, "largest step " + servo.maxStepDeg);
    }

    @Test
    void reachesBothEndsAndStaysInBoundsForAnyHandPosition() {
        drive(60, 5, -5, 5);
        assertEquals(new ArmCommand(180, 180, 180), servo.angle);
        drive(90, -5, 5, -5);
        assertEquals(new ArmCommand(0, 0, 0), servo.angle);
        Random random = new Random(7);
        for (int i = 0; i < 300; i++) {
            drive(1, (random.nextDouble() - 0.5) * 1e6, (random.nextDouble() - 0.5) * 1e6, random.nextGaussian());
        }
        for (int i = 0; i < 30; i++) {
            // Alternating extremes would overflow an unguarded FIR (its taps have both signs) to NaN.
            double extreme = i % 2 == 0 ? Double.MAX_VALUE : -Double.MAX_VALUE;
            drive(1, extreme, -extreme, extreme);
        }
        assertTrue(servo.maxStepDeg <= MAX_STEP_DEG, "largest step " + servo.maxStepDeg);
    }

    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3, 4, 5})
    void sendsNothingAtRestUnderTypicalNoise(long seed) {
        SyntheticHand hand = new SyntheticHand(Trajectory.REST, Noise.TYPICAL, seed);
        for (int k = 0; k < 45; k++) {
            controller.update(new HandSample(SyntheticHand.tMs(k), TrackingStatus.OK, hand.measuredXNorm(k), 0, 0));
        }
        int sent = 0;
        for (int k = 45; k < 45 + 300; k++) {
            if (controller.update(new HandSample(SyntheticHand.tMs(k), TrackingStatus.OK, hand.measuredXNorm(k), 0, 0)).isPresent()) {
                sent++;
            }
        }
        assertEquals(0, sent, "commands sent in 10 s at rest");
        assertEquals(map(0.25, 0), controller.smoothedAnglesDeg()[0], 1.0);
    }

    @Test
    void holdsOnLostAndRampsWhenTheHandComesBackElsewhere() {
        drive(60, 0.3, 0, 0);
        ArmCommand held = servo.angle;
        for (int i = 0; i < 60; i++, frame++) {
            assertEquals(Optional.empty(), controller.update(HandSample.lost(SyntheticHand.tMs(frame))));
        }
        assertEquals(held, servo.angle);
        servo.maxStepDeg = 0;
        drive(90, -0.3, 0, 0);
        assertTrue(servo.maxStepDeg <= MAX_STEP_DEG, "jump after loss: " + servo.maxStepDeg);
        assertEquals(map(-0.3, 0), servo.angle.xDeg(), 1.0);
    }

    @Test
    void recentreRampsToTheNewTargetWithoutAJump() {
        drive(60, 0.4, 0.4, 0);
        assertEquals(new ArmCommand(180, 0, 90), servo.angle);
        controller.recentre();
        servo.maxStepDeg = 0;
        int framesToCentre = 0;
        while (!servo.angle.equals(ArmCommand.CENTRE) && framesToCentre < 120) {
            drive(1, 0, 0, 0);
            framesToCentre++;
        }
        assertEquals(ArmCommand.CENTRE, servo.angle);
        double recentreStepDeg = TUNING.recentreRateDegPerS() * 0.034 + 1;
        assertTrue(servo.maxStepDeg <= recentreStepDeg, "step " + servo.maxStepDeg);
        // 90 degrees at the re-centre rate: about a second, never in a few frames.
        assertTrue(framesToCentre >= 0.9 * 90 / TUNING.recentreRateDegPerS() * 30, "frames " + framesToCentre);
        servo.maxStepDeg = 0;
        drive(30, 0.4, 0, 0);
        assertTrue(servo.maxStepDeg > recentreStepDeg, "after arriving, the normal rate applies again");
    }

    @Test
    void holdsAnOutputForWhichNoRuleFired() throws Exception {
        FuzzySystem coupled = Fcl.parse("coupled.fcl", read("fuzzy/coupled.fcl"));
        FuzzyArmController sparse = new FuzzyArmController(coupled, TUNING);
        ArmCommand last = null;
        for (int k = 0; k < 60; k++) {
            last = sparse.update(new HandSample(SyntheticHand.tMs(k), TrackingStatus.OK, -0.3, -0.3, 0)).orElse(last);
        }
        assertTrue(coupled.evaluate(-0.3, 0).get(1).isEmpty(), "test setup: no shoulder rule at dy = 0");
        assertTrue(coupled.evaluate(-0.3, -0.02).get(1).isEmpty(), "test setup: no shoulder rule at dy = -0.02");
        double[] shoulderDeg = new double[150];
        for (int k = 60; k < 150; k++) {
            // The hand comes down smoothly over a second into the region no shoulder rule covers.
            double dyNorm = -0.3 + 0.28 * Math.min(1, (k - 60) / 30.0);
            sparse.update(new HandSample(SyntheticHand.tMs(k), TrackingStatus.OK, -0.3, dyNorm, 0));
            shoulderDeg[k] = sparse.smoothedAnglesDeg()[1];
        }
        // Once the filtered dy has left the last rule's support, the shoulder keeps the angle that
        // rule gave (the "high" set) instead of falling to some default.
        assertEquals(shoulderDeg[120], shoulderDeg[149], 0);
        assertTrue(shoulderDeg[149] > 120, "shoulder " + shoulderDeg[149]);
        assertTrue(last != null && last.yDeg() > 120, "shoulder raised before: " + last);
    }

    /** The z angle (a straight line of the filtered zNorm) before the quantiser, after one frame. */
    private double zAfter(FuzzyArmController c, long tMs, double zNorm) {
        c.update(new HandSample(tMs, TrackingStatus.OK, 0, 0, zNorm));
        return c.smoothedAnglesDeg()[2];
    }

    @Test
    void afterAGapLongerThanTheResetTimeTheFiltersStartFromTheNewSample() {
        // A small step (4.5 degrees, within one frame's rate limit): with the filters restarted the
        // arm aims at the new position itself; had they kept the hand from before the gap, the
        // first frame after it would be a blend of old and new.
        double stepNorm = 0.02;
        double targetDeg = 90 + TUNING.zGainDegPerNorm() * stepNorm;
        long gapMs = (long) TUNING.gapResetMs();
        for (long[] gap : new long[][] {{gapMs + 1, 1}, {gapMs, 0}}) {
            FuzzyArmController c = new FuzzyArmController(rules, TUNING);
            long tMs = 0;
            for (int k = 0; k < 60; k++, tMs += 33) {
                zAfter(c, tMs, 0);
            }
            double zDeg = zAfter(c, tMs - 33 + gap[0], stepNorm);
            if (gap[1] == 1) {
                assertEquals(targetDeg, zDeg, 1e-9, "after a gap of " + gap[0] + " ms");
            } else {
                assertTrue(zDeg < targetDeg - 1, "a gap of exactly " + gap[0] + " ms is still smoothed: " + zDeg);
            }
        }
    }

    @Test
    void afterAGapBothFilterStagesForgetTheHandFromBeforeIt() {
        // Not only the first frame after the gap: the tremor FIR's history and the One Euro
        // stage's state both restart there, so a hand held at the new position stays aimed at it
        // instead of being pulled back toward the frames before the gap.
        double stepNorm = 0.02;
        double targetDeg = 90 + TUNING.zGainDegPerNorm() * stepNorm;
        FuzzyArmController c = new FuzzyArmController(rules, TUNING);
        long tMs = 0;
        for (int k = 0; k < 60; k++, tMs += 33) {
            zAfter(c, tMs, 0);
        }
        tMs += (long) TUNING.gapResetMs();
        for (int k = 0; k < 10; k++, tMs += 33) {
            assertEquals(targetDeg, zAfter(c, tMs, stepNorm), 1e-6, "frame " + k + " after the gap");
        }
    }

    @Test
    void recentreRestartsTheFiltersFromTheNextFrame() {
        FuzzyArmController c = new FuzzyArmController(rules, TUNING);
        for (int k = 0; k < 60; k++) {
            zAfter(c, SyntheticHand.tMs(k), 0);
        }
        c.recentre();
        // Under one frame's re-centre ramp (90 deg/s): reached at once when the filters restart.
        double stepNorm = 0.005;
        assertEquals(90 + TUNING.zGainDegPerNorm() * stepNorm, zAfter(c, SyntheticHand.tMs(60), stepNorm), 1e-9);
        FuzzyArmController kept = new FuzzyArmController(rules, TUNING);
        for (int k = 0; k < 60; k++) {
            zAfter(kept, SyntheticHand.tMs(k), 0);
        }
        assertTrue(zAfter(kept, SyntheticHand.tMs(60), stepNorm) < 90 + TUNING.zGainDegPerNorm() * stepNorm * 0.8,
                "without recentre() the same step is smoothed");
    }

    @Test
    void atRestTheOneEuroStageSmoothsBeyondWhatTheTremorFilterDoes() {
        // The One Euro stage runs in seconds (its cutoff is in Hz): fed the frame time in the wrong
        // unit it would pass everything, leaving only the FIR's smoothing.
        Random random = new Random(11);
        double[] noise = new double[600];
        for (int k = 0; k < noise.length; k++) {
            noise[k] = 0.004 * random.nextGaussian();
        }
        TremorFir firAlone = new TremorFir(TUNING.firTaps(), TUNING.firDelayFrames(), TUNING.framePeriodMs(),
                TUNING.tremorLowHz(), TUNING.tremorHighHz(), TUNING.tremorToSensorRatio());
        double[] firOut = new double[noise.length];
        double[] controllerOut = new double[noise.length];
        for (int k = 0; k < noise.length; k++) {
            firOut[k] = firAlone.filter(noise[k]);
            controllerOut[k] = (zAfter(controller, SyntheticHand.tMs(k), noise[k]) - 90) / TUNING.zGainDegPerNorm();
        }
        double firSd = sdFrom(firOut, 60);
        double controllerSd = sdFrom(controllerOut, 60);
        assertTrue(controllerSd < 0.75 * firSd, "controller " + controllerSd + " FIR alone " + firSd);
    }

    private static double sdFrom(double[] values, int from) {
        double sum = 0;
        double squares = 0;
        int n = values.length - from;
        for (int k = from; k < values.length; k++) {
            sum += values[k];
            squares += values[k] * values[k];
        }
        return Math.sqrt(squares / n - (sum / n) * (sum / n));
    }

    @Test
    void nonFiniteOrStaleFramesChangeNothing() {
        drive(30, 0.2, 0, 0);
        double[] before = controller.smoothedAnglesDeg();
        long now = SyntheticHand.tMs(frame);
        assertEquals(Optional.empty(), controller.update(new HandSample(now, TrackingStatus.OK, Double.NaN, 0, 0)));
        assertEquals(Optional.empty(), controller.update(new HandSample(now, TrackingStatus.PARTIAL, 0, Double.POSITIVE_INFINITY, 0)));
        assertEquals(Optional.empty(), controller.update(new HandSample(SyntheticHand.tMs(frame - 1), TrackingStatus.OK, -0.4, 0, 0)));
        assertEquals(before[0], controller.smoothedAnglesDeg()[0], 0);
        drive(1, 0.2, 0, 0);
        assertEquals(before[0], controller.smoothedAnglesDeg()[0], 0.5);
    }

    @Test
    void firstCommandIsTheCentreAndLaterOnesRampFromIt() {
        Optional<ArmCommand> first = controller.update(new HandSample(0, TrackingStatus.OK, 0.4, -0.4, 0));
        assertEquals(Optional.of(ArmCommand.CENTRE), first);
        ArmCommand second = controller.update(new HandSample(33, TrackingStatus.OK, 0.4, -0.4, 0)).orElseThrow();
        assertEquals(100, second.xDeg(), 1);
        assertEquals(100, second.yDeg(), 1);
        FuzzyArmController still = new FuzzyArmController(rules, TUNING);
        assertEquals(Optional.of(ArmCommand.CENTRE), still.update(new HandSample(0, TrackingStatus.OK, 0, 0, 0)));
        assertFalse(still.update(new HandSample(33, TrackingStatus.OK, 0, 0, 0)).isPresent());
    }

    @Test
    void refusesRuleFilesWithoutTheControllersVariables() throws FclException {
        String renamed = read("fuzzy/coupled.fcl").replace("shoulder", "elbow");
        FuzzySystem other = Fcl.parse("renamed.fcl", renamed);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new FuzzyArmController(other, TUNING));
        assertTrue(e.getMessage().contains("output shoulder"), e.getMessage());
    }

    private static String read(String resource) {
        try (var in = FuzzyArmControllerTest.class.getResourceAsStream(resource)) {
            return new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        } catch (java.io.IOException | NullPointerException e) {
            throw new AssertionError("missing test resource " + resource, e);
        }
    }
}
