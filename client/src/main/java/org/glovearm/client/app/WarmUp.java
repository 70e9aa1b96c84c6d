package org.glovearm.client.app;

import java.util.List;
import java.util.Optional;
import org.glovearm.client.base.Clock;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.protocol.ArmCommand;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;

/**
 * Runs the per-frame path once per synthetic frame, before the first real one, on a detector and
 * a controller of their own that are then thrown away. The JVM interprets a method until it has
 * run a few hundred times: at 30 fps that is the first seconds of a run, and there a frame took
 * 0.7 to 1.1 ms from ready to written instead of 0.3 ms (docs/benchmarks.md, "Client
 * application"). The frames show a glove of five bright discs circling over a dim gradient, with
 * a dark frame now and then, so both the tracking window and the full search are run, and the
 * controller sees the hand move. Nothing is sent: the pipeline has no links.
 */
final class WarmUp {
    /** Every this many frames the glove is out of sight: the lost, then full-search path. */
    private static final int DARK_EVERY = 25;

    /** What the warm-up did: how many frames, how many showed the hand, and the time it took. */
    record Result(int frames, int handFrames, int commands, long elapsedNs) {
    }

    private WarmUp() {
    }

    /**
     * Puts {@code frames} synthetic {@code widthPx x heightPx} frames through {@code detector}
     * and {@code controller}. The caller throws both away afterwards: they have learnt a glove
     * that is not the user's.
     */
    static Result run(HandDetector detector, ArmController controller, int widthPx, int heightPx, int frames,
            Clock clock) {
        return run(detector, controller, ArmServos.PAPER, widthPx, heightPx, frames, clock);
    }

    /** As above, for {@code servos} servos: with 5, roll and grip are measured too, as in the run. */
    static Result run(HandDetector detector, ArmController controller, int servos, int widthPx, int heightPx,
            int frames, Clock clock) {
        long startNs = clock.nowNs();
        ClientPipeline pipeline = new ClientPipeline(detector, controller, List.of(), servos);
        Mat frame = new Mat(heightPx, widthPx, CvType.CV_8UC1);
        int handFrames = 0;
        int commands = 0;
        try {
            for (int i = 0; i < frames; i++) {
                draw(frame, i);
                HandDetection d = pipeline.detect(frame);
                long tMs = Math.round(i * 1000.0 / 30);
                Optional<ArmCommand> command = pipeline.control(pipeline.measure(d, heightPx, tMs));
                if (d.status() == TrackingStatus.OK) {
                    handFrames++;
                }
                if (command.isPresent()) {
                    commands++;
                }
            }
        } finally {
            frame.release();
        }
        return new Result(frames, handFrames, commands, clock.nowNs() - startNs);
    }

    /** Frame {@code i}: a dim vertical gradient and, except on dark frames, the glove. */
    static void draw(Mat frame, int i) {
        int w = frame.cols();
        int h = frame.rows();
        frame.setTo(new Scalar(20));
        Imgproc.rectangle(frame, new Point(0, h / 2.0), new Point(w, h), new Scalar(45), -1);
        if (i % DARK_EVERY == DARK_EVERY - 1) {
            return;
        }
        // Fingertips as offsets from the palm in spans (thumb..little), as a hand holds them.
        double[] ox = {-0.95, -0.42, 0.0, 0.38, 0.72};
        double[] oy = {-0.18, -0.88, -1.0, -0.90, -0.66};
        double spanPx = h / 6.0;
        double angle = 2 * Math.PI * i / 90.0; // one turn every 3 s
        double cx = w / 2.0 + h / 8.0 * Math.cos(angle);
        double cy = h * 0.6 + h / 8.0 * Math.sin(angle);
        int radiusPx = Math.max(2, h / 90);
        for (int led = 0; led < ox.length; led++) {
            Imgproc.circle(frame, new Point(cx + ox[led] * spanPx, cy + oy[led] * spanPx), radiusPx,
                    new Scalar(250), -1, Imgproc.LINE_AA);
        }
    }
}
