// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.ControllerTuning;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.control.OneEuroFilter;
import org.glovearm.client.control.SyntheticHand;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;

/**
 * The "jitter against lag" table: synthetic hand trajectories at 30 fps under three noise
 * levels and several seeds, through raw, EMA, moving average, One Euro and this project's
 * controller, all on the base (x) axis of the shipped rules. Run by scripts/benchmark-smoothing.sh;
 * docs/benchmarks.md defines every column.
 *
 * <p>Baselines filter the angle after the fuzzy map and send it rounded to whole degrees (what the
 * paper's client does); EMA and moving average are tuned here to 0.10 deg rest jitter at typical
 * noise, so the table compares their lag at equal smoothness. The controller filters the
 * displacement before the map and sends through its hysteresis quantiser.
 */
public final class SmoothingBenchmark {
    static final int SEEDS = 8;
    static final double SETTLE_S = 1.0;
    static final double TARGET_REST_JITTER_DEG = 0.10;

    private final FuzzySystem rules = Fcl.loadDefault();

    /** One smoothing method, fresh per run: feed a frame, read the continuous angle and the command. */
    interface Method {
        /** @return the continuous angle commanded for this frame, degrees */
        double angleDeg(int frame, double xNorm);

        /** The whole-degree command in force after the last frame. */
        int commandDeg();
    }

    /** Filters the map's angle with a scalar filter, then rounds: the baselines. */
    private final class AngleFiltered implements Method {
        private final java.util.function.DoubleBinaryOperator filter;
        private int command = 90;

        AngleFiltered(java.util.function.DoubleBinaryOperator filterOfAngleAndDt) {
            this.filter = filterOfAngleAndDt;
        }

        @Override
        public double angleDeg(int frame, double xNorm) {
            double dtS = frame == 0 ? 1 / SyntheticHand.FPS
                    : (SyntheticHand.tMs(frame) - SyntheticHand.tMs(frame - 1)) / 1000.0;
            double angle = filter.applyAsDouble(map(xNorm), dtS);
            command = ArmCommand.clampDeg(angle);
            return angle;
        }

        @Override
        public int commandDeg() {
            return command;
        }
    }

    private final class Controller implements Method {
        private final FuzzyArmController controller;
        private int command = 90;

        private final boolean measureSentCommands;

        Controller(ControllerTuning tuning, boolean measureSentCommands) {
            this.controller = new FuzzyArmController(rules, tuning);
            this.measureSentCommands = measureSentCommands;
        }

        @Override
        public double angleDeg(int frame, double xNorm) {
            controller.update(new HandSample(SyntheticHand.tMs(frame), TrackingStatus.OK, xNorm, 0, 0))
                    .ifPresent(c -> command = c.xDeg());
            return measureSentCommands ? command : controller.smoothedAnglesDeg()[0];
        }

        @Override
        public int commandDeg() {
            return command;
        }
    }

    double map(double xNorm) {
        double angle = rules.evaluate(xNorm, 0).get(0).orElseThrow();
        return Math.max(0, Math.min(180, angle));
    }

    Supplier<Method> raw() {
        return () -> new AngleFiltered((angle, dt) -> angle);
    }

    Supplier<Method> ema(double alpha) {
        return () -> new AngleFiltered(new java.util.function.DoubleBinaryOperator() {
            private double state = Double.NaN;

            @Override
            public double applyAsDouble(double angle, double dt) {
                state = Double.isNaN(state) ? angle : state + alpha * (angle - state);
                return state;
            }
        });
    }

    Supplier<Method> movingAverage(int frames) {
        return () -> new AngleFiltered(new java.util.function.DoubleBinaryOperator() {
            private final double[] window = new double[frames];
            private int count;

            @Override
            public double applyAsDouble(double angle, double dt) {
                window[count % frames] = angle;
                count++;
                int n = Math.min(count, frames);
                double sum = 0;
                for (int i = 0; i < n; i++) {
                    sum += window[i];
                }
                return sum / n;
            }
        });
    }

    Supplier<Method> oneEuro(double minCutoffHz, double beta, double dCutoffHz) {
        return () -> new AngleFiltered(new java.util.function.DoubleBinaryOperator() {
            private final OneEuroFilter filter = new OneEuroFilter(minCutoffHz, beta, dCutoffHz);

            @Override
            public double applyAsDouble(double angle, double dt) {
                return filter.filter(angle, dt);
            }
        });
    }

    /**
     * @param measureSentCommands false: figures on the continuous angle before the quantiser, like
     *     the baselines; true: on the whole-degree commands actually sent
     */
    Supplier<Method> controller(ControllerTuning tuning, boolean measureSentCommands) {
        return () -> new Controller(tuning, measureSentCommands);
    }

    /** The figures of one method at one noise level, averaged over the seeds. */
    record Row(double restJitterDeg, double movingJitterDeg, double restChangesPerS, double step90Ms,
            double meanLagMs, double overshootPct) {}

    /** One run's continuous angles and commands. */
    private record Run(double[] angles, int[] commands) {}

    private Run run(Supplier<Method> method, Trajectory trajectory, Noise noise, long seed) {
        SyntheticHand hand = new SyntheticHand(trajectory, noise, seed);
        Method m = method.get();
        int frames = trajectory.frames();
        double[] angles = new double[frames];
        int[] commands = new int[frames];
        for (int k = 0; k < frames; k++) {
            angles[k] = m.angleDeg(k, hand.measuredXNorm(k));
            commands[k] = m.commandDeg();
        }
        return new Run(angles, commands);
    }

    Row measure(Supplier<Method> method, Noise noise) {
        double restJitter = 0;
        double restChanges = 0;
        double movingJitter = 0;
        double step90 = 0;
        double lag = 0;
        double overshoot = 0;
        int movingCount = 0;
        for (long seed = 1; seed <= SEEDS; seed++) {
            Run rest = run(method, Trajectory.REST, noise, seed);
            restJitter += standardDeviation(rest.angles(), firstSettled());
            restChanges += changesPerS(rest.commands(), firstSettled());
            Run step = run(method, Trajectory.STEP, noise, seed);
            step90 += step90Ms(step.angles());
            overshoot += (overshootPct(step.angles(), Trajectory.STEP) + overshootPct(
                    run(method, Trajectory.MIN_JERK_REACH, noise, seed).angles(), Trajectory.MIN_JERK_REACH)) / 2;
            for (Trajectory trajectory : Trajectory.values()) {
                if (trajectory.moving()) {
                    Run noisy = run(method, trajectory, noise, seed);
                    Run clean = run(method, trajectory, Noise.NONE, seed);
                    movingJitter += rmsDifference(noisy.angles(), clean.angles(), firstSettled() / 2);
                    lag += lagMs(noisy.angles(), trajectory);
                    movingCount++;
                }
            }
        }
        return new Row(restJitter / SEEDS, movingJitter / movingCount, restChanges / SEEDS, step90 / SEEDS,
                lag / movingCount, overshoot / SEEDS);
    }

    private static int firstSettled() {
        return (int) Math.round(SETTLE_S * SyntheticHand.FPS);
    }

    private static double standardDeviation(double[] values, int from) {
        double mean = 0;
        for (int k = from; k < values.length; k++) {
            mean += values[k];
        }
        mean /= values.length - from;
        double sum = 0;
        for (int k = from; k < values.length; k++) {
            sum += (values[k] - mean) * (values[k] - mean);
        }
        return Math.sqrt(sum / (values.length - from));
    }

    private static double changesPerS(int[] commands, int from) {
        int changes = 0;
        for (int k = from + 1; k < commands.length; k++) {
            if (commands[k] != commands[k - 1]) {
                changes++;
            }
        }
        return changes / ((commands.length - from - 1) / SyntheticHand.FPS);
    }

    private static double rmsDifference(double[] a, double[] b, int from) {
        double sum = 0;
        for (int k = from; k < a.length; k++) {
            sum += (a[k] - b[k]) * (a[k] - b[k]);
        }
        return Math.sqrt(sum / (a.length - from));
    }

    private final java.util.Map<Trajectory, double[]> idealByMs = new java.util.EnumMap<>(Trajectory.class);

    /** The ideal angle (the map of the clean position), tabulated per millisecond from -1 s. */
    private double ideal(Trajectory trajectory, double tS) {
        double[] table = idealByMs.computeIfAbsent(trajectory, t -> {
            double[] values = new double[(int) (t.durationS * 1000) + 1002];
            for (int i = 0; i < values.length; i++) {
                values[i] = map(t.xNorm((i - 1000) / 1000.0));
            }
            return values;
        });
        int index = (int) Math.round(tS * 1000) + 1000;
        return table[Math.max(0, Math.min(table.length - 1, index))];
    }

    /** Time from the step until the angle first covers 90% of it. */
    private double step90Ms(double[] angles) {
        double from = ideal(Trajectory.STEP, 0);
        double to = ideal(Trajectory.STEP, 2);
        for (int k = firstSettled(); k < angles.length; k++) {
            if ((angles[k] - from) >= 0.9 * (to - from)) {
                return SyntheticHand.tMs(k) - SETTLE_S * 1000;
            }
        }
        return Double.POSITIVE_INFINITY;
    }

    private double overshootPct(double[] angles, Trajectory trajectory) {
        double from = ideal(trajectory, 0);
        double to = ideal(trajectory, trajectory.durationS);
        double peak = Double.NEGATIVE_INFINITY;
        for (int k = firstSettled(); k < angles.length; k++) {
            peak = Math.max(peak, angles[k]);
        }
        return Math.max(0, (peak - to) / (to - from) * 100);
    }

    /** The delay that best aligns the output with the ideal angle, searched 0..400 ms in 1 ms steps. */
    private double lagMs(double[] angles, Trajectory trajectory) {
        double bestLag = 0;
        double bestError = Double.POSITIVE_INFINITY;
        int from = firstSettled() / 2;
        for (int lagMs = 0; lagMs <= 400; lagMs++) {
            double error = 0;
            for (int k = from; k < angles.length; k++) {
                double tS = (SyntheticHand.tMs(k) - lagMs) / 1000.0;
                double d = angles[k] - ideal(trajectory, tS);
                error += d * d;
            }
            if (error < bestError) {
                bestError = error;
                bestLag = lagMs;
            }
        }
        return bestLag;
    }

    /** Smallest smoothing of a one-parameter family that meets the rest-jitter target at typical noise. */
    double tuneEmaAlpha() {
        double lo = 0.001;
        double hi = 1;
        for (int i = 0; i < 30; i++) {
            double mid = Math.sqrt(lo * hi);
            if (restJitter(ema(mid)) > TARGET_REST_JITTER_DEG) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        return lo;
    }

    int tuneMovingAverageFrames() {
        int frames = 1;
        while (restJitter(movingAverage(frames)) > TARGET_REST_JITTER_DEG && frames < 60) {
            frames++;
        }
        return frames;
    }

    private double restJitter(Supplier<Method> method) {
        double sum = 0;
        for (long seed = 1; seed <= SEEDS; seed++) {
            sum += standardDeviation(run(method, Trajectory.REST, Noise.TYPICAL, seed).angles(), firstSettled());
        }
        return sum / SEEDS;
    }

    /**
     * Rest jitter of the controller with the hand held at other positions: the map's slope varies
     * (docs/fuzzy.md), and the jitter with it. The REST trajectory's noise, shifted.
     */
    double controllerRestJitterAt(ControllerTuning tuning, double xNorm, Noise noise) {
        double sum = 0;
        for (long seed = 1; seed <= SEEDS; seed++) {
            SyntheticHand hand = new SyntheticHand(Trajectory.REST, noise, seed);
            Method method = controller(tuning, false).get();
            double[] angles = new double[Trajectory.REST.frames()];
            for (int k = 0; k < angles.length; k++) {
                angles[k] = method.angleDeg(k, hand.measuredXNorm(k) - Trajectory.REST.xNorm(0) + xNorm);
            }
            sum += standardDeviation(angles, firstSettled());
        }
        return sum / SEEDS;
    }

    public static void main(String[] args) {
        SmoothingBenchmark bench = new SmoothingBenchmark();
        double alpha = bench.tuneEmaAlpha();
        int frames = bench.tuneMovingAverageFrames();
        ControllerTuning tuning = ControllerTuning.defaults();
        List<String> names = new ArrayList<>();
        List<Supplier<Method>> methods = new ArrayList<>();
        names.add("raw");
        methods.add(bench.raw());
        names.add(String.format(Locale.ROOT, "EMA (alpha %.3f)", alpha));
        methods.add(bench.ema(alpha));
        names.add("moving average (" + frames + " frames)");
        methods.add(bench.movingAverage(frames));
        names.add("One Euro (1.0 Hz, 0.01, 0.25 Hz)");
        methods.add(bench.oneEuro(1.0, 0.01, 0.25));
        names.add("glovearm controller");
        methods.add(bench.controller(tuning, false));
        names.add("glovearm controller, sent commands");
        methods.add(bench.controller(tuning, true));
        System.out.printf(Locale.ROOT, "%d seeds, 30 fps, %.0f px frame height, base axis of default.fcl; %s%n",
                SEEDS, SyntheticHand.FRAME_HEIGHT_PX, tuning);
        for (Noise noise : List.of(Noise.LOW, Noise.TYPICAL, Noise.HIGH)) {
            System.out.println();
            System.out.println("Noise: " + noise.name());
            System.out.println("| method | rest jitter (deg RMS) | moving jitter (deg RMS) | commands/s at rest "
                    + "| step to 90% (ms) | mean lag (ms) | overshoot (%) |");
            System.out.println("|---|---:|---:|---:|---:|---:|---:|");
            for (int i = 0; i < methods.size(); i++) {
                Row row = bench.measure(methods.get(i), noise);
                System.out.printf(Locale.ROOT, "| %s | %.3f | %.3f | %.2f | %.0f | %.0f | %.1f |%n", names.get(i),
                        row.restJitterDeg(), row.movingJitterDeg(), row.restChangesPerS(), row.step90Ms(),
                        row.meanLagMs(), row.overshootPct());
            }
        }
        System.out.println();
        System.out.print("Controller rest jitter (deg RMS) at typical noise, hand held at dxNorm:");
        for (double xNorm : new double[] {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.36}) {
            System.out.printf(Locale.ROOT, " %.2f: %.3f;", xNorm,
                    bench.controllerRestJitterAt(tuning, xNorm, Noise.TYPICAL));
        }
        System.out.println();
    }
}
