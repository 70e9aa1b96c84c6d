// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import java.util.Optional;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;

/**
 * The client's controller: hand displacement to servo commands, frame by frame.
 *
 * <p>Per frame: each normalised input (dx, dy, z) is smoothed by an {@link AxisFilter}; dx and dy
 * go through the fuzzy rules (outputs {@code base} and {@code shoulder}), z through a straight
 * line (or, with {@link #cartesian}, all three through the claw's inverse kinematics); each angle is clamped to 0..180, rate limited and quantised with hysteresis. A command is
 * returned only when a whole-degree angle changed.
 *
 * <ul>
 *   <li>LOST frames, and frames with a non-finite value or a time not after the previous
 *       frame's, return empty and change nothing: the arm holds.</li>
 *   <li>PARTIAL frames are used like OK ones: the vision stage already decided the estimate is
 *       worth using (docs/vision.md), and the filters absorb its extra noise.</li>
 *   <li>An output for which no rule fired holds its last target.</li>
 *   <li>After a gap longer than {@code gapResetMs} (lost tracking, dropped frames) the filters
 *       restart from the new sample and the rate limiter walks the arm there: no jump.</li>
 *   <li>{@link #recentre()}: the next frame's displacement is relative to a new reference, so the
 *       filters restart from it and the arm ramps to the new target at
 *       {@code recentreRateDegPerS}.</li>
 *   <li>The first frame sends {@link ArmCommand#CENTRE} and later moves ramp from there: the
 *       firmware drives no pulses before its first command (docs/protocol.md, "Power-up"), so
 *       the first command is the one move that cannot be ramped, and it goes to the centre.</li>
 * </ul>
 *
 * <p>Pure logic: time only from {@link HandSample#tMs()}. Not thread-safe; one pipeline thread
 * calls it.
 */
public final class FuzzyArmController implements ArmController {
    private static final int X = 0;
    private static final int Y = 1;
    private static final int Z = 2;
    /** Larger displacements than this (frame heights) are taken as this. */
    private static final double MAX_ABS_NORM = 4;

    private final ControllerTuning tuning;
    private final FrameStep frames;
    private final JointMap map;
    private final AxisFilter[] filters = new AxisFilter[3];
    private final RateLimiter[] limiters = new RateLimiter[3];
    private final HysteresisQuantiser[] quantisers = new HysteresisQuantiser[3];
    private final double[] targetsDeg = {90, 90, 90};
    private final double[] mapTargetsDeg = new double[3];
    private boolean restartFilters = true;
    private boolean recentring;
    private ArmCommand lastSent;

    /**
     * @param rules  a fuzzy system with inputs dxNorm and dyNorm and outputs base and shoulder (in
     *               degrees); other inputs or outputs are refused, since nothing would feed them
     * @param tuning the temporal stages' parameters
     */
    public FuzzyArmController(FuzzySystem rules, ControllerTuning tuning) {
        this(new RulesMap(rules, tuning), tuning);
    }

    private FuzzyArmController(JointMap map, ControllerTuning tuning) {
        this.tuning = tuning;
        this.frames = new FrameStep(tuning);
        this.map = map;
        for (int axis = 0; axis < 3; axis++) {
            filters[axis] = new AxisFilter(tuning);
            limiters[axis] = new RateLimiter(90);
            quantisers[axis] = new HysteresisQuantiser(tuning.hysteresisDeg(), 90);
        }
    }

    /**
     * {@code --mapping cartesian}: the same temporal stages round the claw's inverse kinematics
     * instead of the rules. The smoothing acts on the hand's displacement, before the map, so a
     * straight hand path stays a straight claw path (to a millimetre at a hand's speeds: the One
     * Euro stage's lag differs a little between axes moving at different speeds).
     */
    public static FuzzyArmController cartesian(CartesianMapping mapping, ControllerTuning tuning) {
        return new FuzzyArmController(mapping, tuning);
    }

    /** The paper's map: dx and dy through the fuzzy rules (base, shoulder), z through a straight line. */
    private static final class RulesMap implements JointMap {
        private final FuzzySystem rules;
        private final double zGainDegPerNorm;
        private final int dxInput;
        private final int dyInput;
        private final int baseOutput;
        private final int shoulderOutput;
        private final double[] in = new double[2];
        private final double[] out = new double[2];

        RulesMap(FuzzySystem rules, ControllerTuning tuning) {
            this.rules = rules.copy();
            this.zGainDegPerNorm = tuning.zGainDegPerNorm();
            this.dxInput = require(this.rules.inputIndex("dxNorm"), "input dxNorm");
            this.dyInput = require(this.rules.inputIndex("dyNorm"), "input dyNorm");
            this.baseOutput = require(this.rules.outputIndex("base"), "output base");
            this.shoulderOutput = require(this.rules.outputIndex("shoulder"), "output shoulder");
            if (this.rules.inputs().size() != 2 || this.rules.outputs().size() != 2) {
                throw new IllegalArgumentException("rule file " + rules.name()
                        + " must have exactly the inputs dxNorm, dyNorm and the outputs base, shoulder");
            }
        }

        private int require(int index, String what) {
            if (index < 0) {
                throw new IllegalArgumentException("rule file " + rules.name() + " has no " + what);
            }
            return index;
        }

        @Override
        public void targetsDeg(double dxNorm, double dyNorm, double zNorm, double[] targetsDeg) {
            in[dxInput] = dxNorm;
            in[dyInput] = dyNorm;
            rules.evaluateInto(in, out);
            targetsDeg[X] = out[baseOutput];
            targetsDeg[Y] = out[shoulderOutput];
            targetsDeg[Z] = 90 + zGainDegPerNorm * zNorm;
        }
    }

    /** The shipped rules (default.fcl) with the default tuning. */
    public static FuzzyArmController withDefaults() {
        return new FuzzyArmController(Fcl.loadDefault(), ControllerTuning.defaults());
    }

    @Override
    public Optional<ArmCommand> update(HandSample sample) {
        if (sample.status() == TrackingStatus.LOST || !finite(sample)) {
            // A non-finite measurement is no measurement: holding beats poisoning the filters.
            return Optional.empty();
        }
        if (!frames.advance(sample.tMs())) {
            return Optional.empty();
        }
        if (frames.gap()) {
            restartFilters = true;
        }
        double dtMs = frames.dtMs();
        double stepMs = frames.stepMs();
        double[] xNorm = {bounded(sample.dxNorm()), bounded(sample.dyNorm()), bounded(sample.zNorm())};
        smooth(xNorm, dtMs / 1000);
        updateTargets(xNorm);
        return send(moveTowardTargets(stepMs));
    }

    /**
     * No hand in a frame is more than a frame width or so from its reference; bounding first keeps
     * an absurd value (1e308) from overflowing the filters' sums into infinities and NaN.
     */
    private static double bounded(double xNorm) {
        return Math.max(-MAX_ABS_NORM, Math.min(MAX_ABS_NORM, xNorm));
    }

    private static boolean finite(HandSample sample) {
        return Double.isFinite(sample.dxNorm()) && Double.isFinite(sample.dyNorm()) && Double.isFinite(sample.zNorm());
    }

    @Override
    public void recentre() {
        restartFilters = true;
        recentring = true;
    }

    private void smooth(double[] xNorm, double dtS) {
        for (int axis = 0; axis < 3; axis++) {
            if (restartFilters) {
                filters[axis].reset(xNorm[axis]);
            } else {
                xNorm[axis] = filters[axis].filter(xNorm[axis], dtS);
            }
        }
        restartFilters = false;
    }

    private void updateTargets(double[] xNorm) {
        map.targetsDeg(xNorm[X], xNorm[Y], xNorm[Z], mapTargetsDeg);
        for (int axis = 0; axis < 3; axis++) {
            holdOrSet(axis, mapTargetsDeg[axis]);
        }
    }

    private void holdOrSet(int axis, double angleDeg) {
        if (!Double.isNaN(angleDeg)) {
            targetsDeg[axis] = Math.max(ArmCommand.MIN_DEG, Math.min(ArmCommand.MAX_DEG, angleDeg));
        }
    }

    /** @param stepMs elapsed time, capped so that a long gap never licenses a jump */
    private ArmCommand moveTowardTargets(double stepMs) {
        double rate = recentring ? tuning.recentreRateDegPerS() : tuning.rateLimitDegPerS();
        boolean arrived = true;
        int[] angles = new int[3];
        for (int axis = 0; axis < 3; axis++) {
            double valueDeg = limiters[axis].step(targetsDeg[axis], rate, stepMs);
            arrived &= Math.abs(valueDeg - targetsDeg[axis]) < tuning.hysteresisDeg();
            angles[axis] = quantisers[axis].quantise(valueDeg);
        }
        if (arrived) {
            recentring = false;
        }
        return new ArmCommand(angles[X], angles[Y], angles[Z]);
    }

    private Optional<ArmCommand> send(ArmCommand command) {
        if (command.equals(lastSent)) {
            return Optional.empty();
        }
        lastSent = command;
        return Optional.of(command);
    }

    /**
     * The continuous angle of each axis after the rate limiter and before the quantiser (x, y, z),
     * in degrees: what is being commanded, not what a servo measured.
     */
    public double[] smoothedAnglesDeg() {
        return new double[] {limiters[X].valueDeg(), limiters[Y].valueDeg(), limiters[Z].valueDeg()};
    }
}
