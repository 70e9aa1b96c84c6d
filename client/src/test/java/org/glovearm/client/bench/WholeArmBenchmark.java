// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.app.ClientPipeline;
import org.glovearm.client.app.FrameResult;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.CartesianMapping;
import org.glovearm.client.control.ControllerTuning;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.WristClawController;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Threads;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Issue 15's speed goal: vision plus control, one 640x480 frame through the stages of {@link ClientPipeline}
 * (default detector, reference, controller; no link), within 0.15 ms. {@code paper} is today's
 * three-servo path, {@code wholeArm} adds roll, grip and the wrist and claw rules ({@code --servos
 * 5}), {@code cartesian} the claw's inverse kinematics instead of the joint rules, and
 * {@code cartesianWholeArm} both. Same frames as {@link VisionBenchmark} (a circling hand,
 * replayed in order at 30 fps), one thread, OpenCV held to one thread. SampleTime: the median.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Djava.library.path=/usr/lib/jni")
@Threads(1)
public class WholeArmBenchmark {
    @Param({"paper", "wholeArm", "cartesian", "cartesianWholeArm"})
    public String path;

    private List<Mat> frames;
    private HandDetector hands;
    private ClientPipeline pipeline;
    private int next;
    private long tMs;

    @Setup(Level.Trial)
    public void setUp() {
        OpenCv.load();
        Core.setNumThreads(1);
        frames = SyntheticFrames.circle(640, 480, SyntheticFrames.LOOP_FRAMES);
        hands = Detectors.create(Detectors.DEFAULT);
        boolean cartesian = path.startsWith("cartesian");
        ArmController joints = cartesian
                ? FuzzyArmController.cartesian(CartesianMapping.markTwo(), ControllerTuning.defaults())
                : FuzzyArmController.withDefaults();
        boolean five = path.endsWith("WholeArm") || path.equals("wholeArm");
        pipeline = five ? ClientPipeline.fiveServos(hands, WristClawController.withDefaults(joints))
                : new ClientPipeline(hands, joints, List.of());
    }

    @Benchmark
    public FrameResult visionAndControl() {
        tMs += 33;
        // The stages as the state machine runs them (DETECT ... FUZZY), without a link to send to.
        Mat gray = frames.get(next);
        HandDetection d = pipeline.detect(gray);
        FrameResult r = pipeline.result(tMs, d, pipeline.control(pipeline.measure(d, gray.rows(), tMs)).orElse(null));
        next = (next + 1) % frames.size();
        return r;
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        hands.close();
        SyntheticFrames.release(frames);
    }
}
