// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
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
 * One frame through every vision stage up to the hand centre (stretch, bright pass, circle
 * search, choice of five, Fig. 4 centre), for the default and the paper detector, at 640x480 and
 * 1280x720, in one run (scripts/benchmark.sh). Frames are a circling hand in memory, replayed in
 * order, so the default detector runs as it does on a live camera: tracking, with its search
 * window. One thread, and OpenCV held to one thread: the goal is per core. SampleTime mode
 * reports the median (p0.50).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = "-Djava.library.path=/usr/lib/jni")
@Threads(1)
public class VisionBenchmark {
    @Param({"640x480", "1280x720"})
    public String size;

    @Param({Detectors.ROBUST, Detectors.PAPER})
    public String detector;

    private List<Mat> frames;
    private HandDetector hands;
    private Mat dark;
    private int next;

    @Setup(Level.Trial)
    public void setUp() {
        OpenCv.load();
        // The goal is per core: OpenCV's own worker threads would spread a frame over both.
        Core.setNumThreads(1);
        String[] wh = size.split("x");
        frames = SyntheticFrames.circle(Integer.parseInt(wh[0]), Integer.parseInt(wh[1]), SyntheticFrames.LOOP_FRAMES);
        hands = Detectors.create(detector);
        dark = new Mat(frames.get(0).size(), CvType.CV_8UC1, new Scalar(25));
    }

    @Benchmark
    public HandDetection detectOneFrame() {
        HandDetection d = hands.detect(frames.get(next));
        next = (next + 1) % frames.size();
        return d;
    }

    /**
     * Re-acquiring: a frame without the hand (dark, the detector reports lost), then a frame with
     * it, which the default detector must search in full. The pair's time is the cost of one
     * full-frame search plus one dark frame.
     */
    @Benchmark
    public HandDetection lostThenFullSearch() {
        hands.detect(dark);
        return detectOneFrame();
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        dark.release();
        hands.close();
        SyntheticFrames.release(frames);
    }
}
