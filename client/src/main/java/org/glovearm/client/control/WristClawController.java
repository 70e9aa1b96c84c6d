// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import org.glovearm.client.base.TrackingStatus;
import java.util.Optional;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;

/**
 * The glove drives all five servos (issue 15, {@code --servos 5}): another controller turns the
 * hand's displacement into base, shoulder and elbow, and this one adds the wrist from the hand's
 * roll and the claw from its grip, each five-angle command {@code (x,y,z,w,g)}.
 *
 * <p>Roll and grip go through the same smoothing stage as x, y and z ({@link AxisFilter}, on
 * values scaled to frame heights of fingertip travel, which the filter's noise design assumes),
 * then through the FCL rules of {@code wrist-claw.fcl} ({@link Fcl#loadWristClaw}; inputs
 * {@code rollDeg}, {@code grip}, outputs {@code wrist}, {@code claw}). The wrist is then rate
 * limited and quantised with hysteresis like the other joints; the claw is made decisive by
 * {@link ClawHysteresis}: only its open or closed angle (the peaks of the rules' two claw sets)
 * is ever sent, so a steady grip sends nothing, and a pinch moves it at once, not at a ramp.
 *
 * <p>A frame without roll or grip (no reference yet, a needed finger hidden) holds the wrist and
 * the claw; the next measured frame restarts their filters from it. A command goes out when any
 * of the five whole-degree angles changed. Pure logic, time only from {@link HandSample#tMs()}.
 */
public final class WristClawController implements ArmController {
    /** Degrees of roll that move the fingertips by about one frame height at the rest span (0.17 H). */
    static final double ROLL_DEG_PER_NORM = 573;
    /**
     * Frame heights the smoothing stage sees per unit of grip. A grip change of 1 moves the thumb
     * by its whole gap to the index, about 0.15 frame height; counting it four times that makes
     * the One Euro stage open faster on a slow pinch (a 10 s pinch at five times the videos' grip
     * noise closes the claw 100 ms after the crossing instead of 167, docs/benchmarks.md), while
     * the claw's band, not the filter, keeps a noisy grip from making it chatter.
     */
    static final double NORM_PER_GRIP = 0.6;
    /** Part of the claw's open-closed travel kept as hysteresis band about the middle. */
    public static final double CLAW_BAND_FRACTION = 0.3;
    private static final double WRIST_START_DEG = 90;

    private final ArmController joints;
    private final FuzzySystem rules;
    private final ControllerTuning tuning;
    private final FrameStep frames;
    private final int rollInput;
    private final int gripInput;
    private final int wristOutput;
    private final int clawOutput;
    private final double[] in = new double[2];
    private final double[] out = new double[2];
    private final AxisFilter rollFilter;
    private final AxisFilter gripFilter;
    private final RateLimiter wristLimiter = new RateLimiter(WRIST_START_DEG);
    private final HysteresisQuantiser wristQuantiser;
    private final ClawHysteresis claw;
    private double wristTargetDeg = WRIST_START_DEG;
    private double clawDeg;
    private ArmCommand lastJoints;
    private ArmCommand lastSent;
    private boolean restartFilters = true;
    private double smoothedRollDeg = Double.NaN;
    private double smoothedGrip = Double.NaN;

    /**
     * @param joints the controller of base, shoulder and elbow (joint or Cartesian mapping)
     * @param rules  a fuzzy system with inputs rollDeg, grip and outputs wrist, claw (degrees)
     * @param tuning the temporal stages' parameters, as for the joints
     */
    public WristClawController(ArmController joints, FuzzySystem rules, ControllerTuning tuning) {
        this.joints = joints;
        this.rules = rules.copy();
        this.tuning = tuning;
        this.frames = new FrameStep(tuning);
        this.rollInput = require(this.rules.inputIndex("rollDeg"), "input rollDeg");
        this.gripInput = require(this.rules.inputIndex("grip"), "input grip");
        this.wristOutput = require(this.rules.outputIndex("wrist"), "output wrist");
        this.clawOutput = require(this.rules.outputIndex("claw"), "output claw");
        if (this.rules.inputs().size() != 2 || this.rules.outputs().size() != 2) {
            throw new IllegalArgumentException("rule file " + rules.name()
                    + " must have exactly the inputs rollDeg, grip and the outputs wrist, claw");
        }
        this.rollFilter = new AxisFilter(tuning);
        this.gripFilter = new AxisFilter(tuning);
        this.wristQuantiser = new HysteresisQuantiser(tuning.hysteresisDeg(), (int) WRIST_START_DEG);
        double closedDeg = clawAt(0);
        double openDeg = clawAt(this.rules.inputs().get(gripInput).max());
        this.claw = new ClawHysteresis(closedDeg, openDeg, CLAW_BAND_FRACTION);
        this.clawDeg = openDeg;
    }

    /** The shipped wrist and claw rules over {@code joints}, with the default tuning. */
    public static WristClawController withDefaults(ArmController joints) {
        return new WristClawController(joints, Fcl.loadWristClaw(), ControllerTuning.defaults());
    }

    private int require(int index, String what) {
        if (index < 0) {
            throw new IllegalArgumentException("rule file " + rules.name() + " has no " + what);
        }
        return index;
    }

    /** The rules' claw angle at {@code grip} with the hand level: the claw's end angles. */
    private double clawAt(double grip) {
        in[rollInput] = 0;
        in[gripInput] = grip;
        rules.evaluateInto(in, out);
        if (Double.isNaN(out[clawOutput])) {
            throw new IllegalArgumentException("rule file " + rules.name() + " sets no claw angle at grip " + grip);
        }
        return out[clawOutput];
    }

    @Override
    public Optional<ArmCommand> update(HandSample sample) {
        Optional<ArmCommand> moved = joints.update(sample);
        moved.ifPresent(c -> lastJoints = c);
        if (lastJoints == null) {
            return Optional.empty();
        }
        stepWristAndClaw(sample);
        ArmCommand command = lastJoints.threeAngles().withWristAndClaw(
                ArmCommand.clampDeg(wristQuantiser.angleDeg()), ArmCommand.clampDeg(clawDeg));
        if (command.equals(lastSent)) {
            return Optional.empty();
        }
        lastSent = command;
        return Optional.of(command);
    }

    private void stepWristAndClaw(HandSample sample) {
        if (sample.status() == TrackingStatus.LOST || !Double.isFinite(sample.rollDeg())
                || !Double.isFinite(sample.grip())) {
            // Held; the filters' memory is of a hand that may have changed meanwhile.
            restartFilters = true;
            return;
        }
        if (!frames.advance(sample.tMs())) {
            return;
        }
        if (frames.gap()) {
            restartFilters = true;
        }
        double dtMs = frames.dtMs();
        double stepMs = frames.stepMs();
        double rollNorm = Math.max(-180, Math.min(180, sample.rollDeg())) / ROLL_DEG_PER_NORM;
        double gripNorm = Math.max(0, Math.min(4, sample.grip())) * NORM_PER_GRIP;
        if (restartFilters) {
            rollFilter.reset(rollNorm);
            gripFilter.reset(gripNorm);
            restartFilters = false;
        } else {
            rollNorm = rollFilter.filter(rollNorm, dtMs / 1000);
            gripNorm = gripFilter.filter(gripNorm, dtMs / 1000);
        }
        smoothedRollDeg = rollNorm * ROLL_DEG_PER_NORM;
        smoothedGrip = gripNorm / NORM_PER_GRIP;
        in[rollInput] = smoothedRollDeg;
        in[gripInput] = smoothedGrip;
        rules.evaluateInto(in, out);
        if (!Double.isNaN(out[wristOutput])) {
            wristTargetDeg = Math.max(ArmCommand.MIN_DEG, Math.min(ArmCommand.MAX_DEG, out[wristOutput]));
        }
        if (!Double.isNaN(out[clawOutput])) {
            clawDeg = claw.decide(out[clawOutput]);
        }
        wristQuantiser.quantise(wristLimiter.step(wristTargetDeg, tuning.rateLimitDegPerS(), stepMs));
    }

    @Override
    public void recentre() {
        joints.recentre();
        // The new reference is the hand as it is now: roll 0 and grip 1, the wrist level and the
        // claw open; the wrist ramps there through its rate limiter.
        restartFilters = true;
        claw.reset();
        clawDeg = clawAt(rules.inputs().get(gripInput).max());
    }

    /** The roll after the smoothing stage, degrees (NaN before the first measured frame). */
    public double smoothedRollDeg() {
        return smoothedRollDeg;
    }

    /** The grip after the smoothing stage (NaN before the first measured frame). */
    public double smoothedGrip() {
        return smoothedGrip;
    }

    /** The wrist's continuous angle after the rate limiter, degrees. */
    public double wristDeg() {
        return wristLimiter.valueDeg();
    }

    /** The claw angle commanded now, degrees. */
    public double clawDeg() {
        return clawDeg;
    }
}
