// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.Locale;
import java.util.Optional;
import java.util.SplittableRandom;
import java.util.function.DoubleUnaryOperator;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.control.WristClawController;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;

/**
 * The wrist's and the claw's figures (docs/benchmarks.md, "Wrist and claw"), deterministic:
 * {@link WristClawController} with the shipped wrist-claw.fcl and the default tuning, 30 fps,
 * capture times in whole milliseconds, 8 seeds per case. Roll and grip noise are white, at the
 * levels measured on the committed videos (typical: roll 0.05 deg, grip 0.002 RMS) and at five
 * times that (high). Run by {@code scripts/benchmark-smoothing.sh --wrist-claw}.
 */
public final class WristClawBenchmark {
    private static final int SEEDS = 8;
    private static final double FRAME_MS = 1000.0 / 30;

    private WristClawBenchmark() {
    }

    private record Noise(String name, double rollDeg, double grip) {
    }

    private static long tMs(int k) {
        return Math.round(k * FRAME_MS);
    }

    /** The grip at which the rules' claw output reaches the closing point: where the claw must close. */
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

    /** Claw: ms from the true grip crossing the threshold to the closed command, worst over seeds. */
    static double closeDelayMs(double pinchS, Noise noise, double threshold) {
        double worst = 0;
        for (int seed = 0; seed < SEEDS; seed++) {
            SplittableRandom rnd = new SplittableRandom(seed);
            WristClawController c = WristClawController.withDefaults(FuzzyArmController.withDefaults());
            long crossed = -1;
            for (int k = 0; k < 30 * (int) (pinchS + 3); k++) {
                double s = Math.max(0, Math.min(1, (k * FRAME_MS / 1000 - 1) / pinchS));
                double grip = 1 - 0.7 * s;
                if (crossed < 0 && grip <= threshold) {
                    crossed = tMs(k);
                }
                Optional<ArmCommand> o = c.update(sample(tMs(k), noise.rollDeg() * rnd.nextGaussian(),
                        grip + noise.grip() * rnd.nextGaussian()));
                if (o.isPresent() && o.get().gDeg() == 30) {
                    // Noise may close it a frame before the true grip crosses: no delay then.
                    worst = Math.max(worst, crossed < 0 ? 0 : tMs(k) - crossed);
                    break;
                }
            }
        }
        return worst;
    }

    /** Claw commands per minute while the grip follows {@code grip(tS)}, mean over seeds (the first frame excluded). */
    static double clawChangesPerMinute(DoubleUnaryOperator grip, Noise noise) {
        double total = 0;
        int frames = 1800;
        for (int seed = 0; seed < SEEDS; seed++) {
            SplittableRandom rnd = new SplittableRandom(100 + seed);
            WristClawController c = WristClawController.withDefaults(FuzzyArmController.withDefaults());
            int last = 90;
            for (int k = 0; k < frames; k++) {
                Optional<ArmCommand> o = c.update(sample(tMs(k), 0, grip.applyAsDouble(k * FRAME_MS / 1000)
                        + noise.grip() * rnd.nextGaussian()));
                if (o.isPresent() && o.get().gDeg() != last) {
                    total++;
                    last = o.get().gDeg();
                }
            }
        }
        return total / SEEDS * (60_000 / (frames * FRAME_MS));
    }

    /** Wrist at a steady roll of 20 deg: {rest jitter deg RMS of the continuous angle, commands/s}. */
    static double[] wristRest(Noise noise) {
        double sq = 0;
        int n = 0;
        double commands = 0;
        for (int seed = 0; seed < SEEDS; seed++) {
            SplittableRandom rnd = new SplittableRandom(200 + seed);
            WristClawController c = WristClawController.withDefaults(FuzzyArmController.withDefaults());
            double mean = 0;
            double[] values = new double[600];
            for (int k = 0; k < 900; k++) {
                Optional<ArmCommand> o = c.update(sample(tMs(k), 20 + noise.rollDeg() * rnd.nextGaussian(), 1));
                if (k >= 300) {
                    values[k - 300] = c.wristDeg();
                    mean += c.wristDeg() / 600;
                    commands += o.isPresent() ? 1 : 0;
                }
            }
            for (double v : values) {
                sq += (v - mean) * (v - mean);
                n++;
            }
        }
        return new double[] {Math.sqrt(sq / n), commands / SEEDS / (600 * FRAME_MS / 1000)};
    }

    /** Wrist: ms for the continuous angle to cover 90% of a 0 -> 40 deg roll step, and its lag on a 0.5 Hz +-30 deg roll. */
    static double[] wristStepAndLag(Noise noise) {
        FuzzySystem rules = Fcl.loadWristClaw();
        double target = rules.evaluate(40, 1).get(0).getAsDouble();
        double step90 = 0;
        double lagMs = 0;
        for (int seed = 0; seed < SEEDS; seed++) {
            SplittableRandom rnd = new SplittableRandom(300 + seed);
            WristClawController c = WristClawController.withDefaults(FuzzyArmController.withDefaults());
            for (int k = 0; k < 120; k++) {
                double roll = k < 30 ? 0 : 40;
                c.update(sample(tMs(k), roll + noise.rollDeg() * rnd.nextGaussian(), 1));
                if (k >= 30 && c.wristDeg() - 90 >= 0.9 * (target - 90)) {
                    step90 += (tMs(k) - tMs(30)) / (double) SEEDS;
                    break;
                }
            }
            WristClawController s = WristClawController.withDefaults(FuzzyArmController.withDefaults());
            int frames = 300;
            double[] out = new double[frames];
            double[] ideal = new double[frames];
            for (int k = 0; k < frames; k++) {
                double tS = tMs(k) / 1000.0;
                double roll = 30 * Math.sin(2 * Math.PI * 0.5 * tS);
                s.update(sample(tMs(k), roll + noise.rollDeg() * rnd.nextGaussian(), 1));
                out[k] = s.wristDeg();
                ideal[k] = rules.evaluate(roll, 1).get(0).getAsDouble();
            }
            lagMs += bestLagMs(out, ideal) / SEEDS;
        }
        return new double[] {step90, lagMs};
    }

    /** The delay (whole ms, interpolated ideal) that best aligns out with ideal after the first second. */
    private static double bestLagMs(double[] out, double[] ideal) {
        double best = Double.POSITIVE_INFINITY;
        int bestLag = 0;
        for (int lag = 0; lag <= 300; lag++) {
            double err = 0;
            for (int k = 30; k < out.length; k++) {
                double t = k * FRAME_MS - lag;
                int i = (int) Math.floor(t / FRAME_MS);
                double f = t / FRAME_MS - i;
                double v = i + 1 < ideal.length ? ideal[i] + (ideal[i + 1] - ideal[i]) * f : ideal[i];
                err += (out[k] - v) * (out[k] - v);
            }
            if (err < best) {
                best = err;
                bestLag = lag;
            }
        }
        return bestLag;
    }

    private static HandSample sample(long tMs, double rollDeg, double grip) {
        return new HandSample(tMs, TrackingStatus.OK, 0, 0, 0, rollDeg, grip);
    }

    public static void main(String[] args) {
        double threshold = closingGrip();
        System.out.printf(Locale.ROOT, "%d seeds, 30 fps, wrist-claw.fcl, claw band %.0f%%, claw closes at grip %.3f%n",
                SEEDS, 100 * WristClawController.CLAW_BAND_FRACTION, threshold);
        System.out.println("| noise | claw: close after crossing, pinch 0.1 / 0.3 / 1 / 3 / 10 s (ms, worst) "
                + "| claw changes/min, steady open / steady pinched (after closing) / hovering at the threshold "
                + "| wrist rest jitter (deg RMS) | wrist commands/s at rest | wrist step to 90% (ms) | wrist lag, 0.5 Hz roll (ms) |");
        System.out.println("|---|---|---|---:|---:|---:|---:|");
        for (Noise noise : new Noise[] {new Noise("typical (roll 0.05 deg, grip 0.002)", 0.05, 0.002),
                new Noise("high (roll 0.25 deg, grip 0.01)", 0.25, 0.01)}) {
            String delays = String.format(Locale.ROOT, "%.0f / %.0f / %.0f / %.0f / %.0f",
                    closeDelayMs(0.1, noise, threshold), closeDelayMs(0.3, noise, threshold),
                    closeDelayMs(1, noise, threshold), closeDelayMs(3, noise, threshold),
                    closeDelayMs(10, noise, threshold));
            String changes = String.format(Locale.ROOT, "%.2f / %.2f / %.2f",
                    clawChangesPerMinute(t -> 1.0, noise), Math.abs(clawChangesPerMinute(t -> t < 1 ? 1.0 : 0.35, noise) - 1),
                    clawChangesPerMinute(t -> threshold + 0.03 * Math.sin(2 * Math.PI * t / 10), noise));
            double[] rest = wristRest(noise);
            double[] stepLag = wristStepAndLag(noise);
            System.out.printf(Locale.ROOT, "| %s | %s | %s | %.3f | %.2f | %.0f | %.0f |%n", noise.name(), delays,
                    changes, rest[0], rest[1], stepLag[0], stepLag[1]);
        }
    }
}
