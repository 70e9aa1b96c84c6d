// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.control.SyntheticHand;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FuzzySystem;
import org.glovearm.protocol.ArmCommand;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Per-frame cost of the controller: both fuzzy axes (and z) through filters, the engine with its
 * exact centroid, rate limiter and quantiser; and the engine alone. Inputs replay a noisy sine so
 * the active sets change from frame to frame. Run by scripts/benchmark.sh FuzzyControllerBenchmark.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class FuzzyControllerBenchmark {
    private static final int FRAMES = 1024;
    private final double[] dx = new double[FRAMES];
    private final double[] dy = new double[FRAMES];
    private FuzzyArmController controller;
    private FuzzySystem engine;
    private final double[] in = new double[2];
    private final double[] out = new double[2];
    private long frame;

    @Setup
    public void setUp() {
        SyntheticHand x = new SyntheticHand(Trajectory.SINE_1HZ, Noise.TYPICAL, 1);
        SyntheticHand y = new SyntheticHand(Trajectory.SINE_1HZ, Noise.TYPICAL, 2);
        for (int k = 0; k < FRAMES; k++) {
            dx[k] = x.measuredXNorm(k) * 1.5;
            dy[k] = -y.measuredXNorm(k) * 1.5;
        }
        controller = FuzzyArmController.withDefaults();
        engine = Fcl.loadDefault();
    }

    @Benchmark
    public Optional<ArmCommand> controllerFrame() {
        int k = (int) (frame % FRAMES);
        frame++;
        return controller.update(new HandSample(SyntheticHand.tMs(frame), TrackingStatus.OK, dx[k], dy[k], 0));
    }

    @Benchmark
    public double[] engineOnly() {
        int k = (int) (frame++ % FRAMES);
        in[0] = dx[k];
        in[1] = dy[k];
        engine.evaluateInto(in, out);
        return out;
    }
}
