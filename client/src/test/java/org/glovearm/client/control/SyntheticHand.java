// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import java.util.Random;

/**
 * A simulated glove for closed-loop tests and the smoothing benchmark: a clean hand trajectory
 * along one image axis, in frame heights, plus the two noises a camera sees (docs/benchmarks.md):
 * white centroid noise and tremor spread over 8..12 Hz. Sampled at a locked frame rate with
 * integer-millisecond capture times, as the capture thread stamps them. Deterministic per seed.
 */
public final class SyntheticHand {
    /** Frame height the pixel noise figures refer to. */
    public static final double FRAME_HEIGHT_PX = 480;
    public static final double FPS = 30;

    /** The trajectories, each from rest; positions in frame heights. */
    public enum Trajectory {
        REST(4.0),
        STEP(3.0),
        MIN_JERK_REACH(3.5),
        FAST_RAMP(3.0),
        SLOW_RAMP(5.5),
        SINE_1HZ(4.0);

        public final double durationS;

        Trajectory(double durationS) {
            this.durationS = durationS;
        }

        /** The clean position at tS, in frame heights. */
        public double xNorm(double tS) {
            return switch (this) {
                case REST -> 0.25;
                case STEP -> tS < 1 ? 0.10 : 0.30;
                case MIN_JERK_REACH -> minJerk(0.05, 0.35, (tS - 1) / 0.8);
                case FAST_RAMP -> 0.05 + 0.5 * clamp(tS - 1, 0, 0.6);
                case SLOW_RAMP -> 0.05 + 0.08 * clamp(tS - 1, 0, 3.75);
                case SINE_1HZ -> 0.2 + 0.1 * Math.sin(2 * Math.PI * tS);
            };
        }

        /** True for the trajectories whose lag and moving jitter are measured. */
        public boolean moving() {
            return this != REST && this != STEP;
        }

        public int frames() {
            return (int) Math.round(durationS * FPS);
        }

        private static double minJerk(double from, double to, double s) {
            double u = clamp(s, 0, 1);
            return from + (to - from) * (10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u);
        }

        private static double clamp(double v, double lo, double hi) {
            return Math.max(lo, Math.min(hi, v));
        }
    }

    /** Noise of one run, pixel RMS at {@link #FRAME_HEIGHT_PX}. */
    public record Noise(String name, double sensorPx, double tremorPx) {
        public static final Noise NONE = new Noise("none", 0, 0);
        public static final Noise LOW = new Noise("low (0.3 px + 0.3 px tremor)", 0.3, 0.3);
        public static final Noise TYPICAL = new Noise("typical (0.5 px + 2 px tremor)", 0.5, 2);
        public static final Noise HIGH = new Noise("high (0.5 px + 6 px tremor)", 0.5, 6);
    }

    private final Trajectory trajectory;
    private final Noise noise;
    private final Random random;
    private final double[] tremorHz = new double[3];
    private final double[] tremorPhase = new double[3];
    private final double modulationPhase;
    private final double tremorAmplitudePx;

    public SyntheticHand(Trajectory trajectory, Noise noise, long seed) {
        this.trajectory = trajectory;
        this.noise = noise;
        this.random = new Random(seed);
        for (int i = 0; i < 3; i++) {
            tremorHz[i] = 8 + 4 * random.nextDouble();
            tremorPhase[i] = 2 * Math.PI * random.nextDouble();
        }
        modulationPhase = 2 * Math.PI * random.nextDouble();
        // Three sines of amplitude A, modulated by 1 + 0.3 sin: RMS = A sqrt(3/2 (1 + 0.045)).
        tremorAmplitudePx = noise.tremorPx() / Math.sqrt(1.5 * (1 + 0.3 * 0.3 / 2));
    }

    /** Capture time of frame k, whole milliseconds. */
    public static long tMs(long frame) {
        return Math.round(frame * 1000.0 / FPS);
    }

    /** The measured displacement at frame k: clean position plus noise (call frames in order). */
    public double measuredXNorm(int frame) {
        double tS = tMs(frame) / 1000.0;
        double tremor = 0;
        for (int i = 0; i < 3; i++) {
            tremor += Math.sin(2 * Math.PI * tremorHz[i] * tS + tremorPhase[i]);
        }
        tremor *= tremorAmplitudePx * (1 + 0.3 * Math.sin(2 * Math.PI * 0.3 * tS + modulationPhase));
        double sensor = noise.sensorPx() * random.nextGaussian();
        return trajectory.xNorm(tS) + (tremor + sensor) / FRAME_HEIGHT_PX;
    }

    public Trajectory trajectory() {
        return trajectory;
    }
}
