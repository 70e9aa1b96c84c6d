// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.sim.video.FrameTruth;
import org.glovearm.sim.video.TruthCsv;
import org.opencv.core.Mat;

/**
 * Runs a detector over one video with ground truth and scores it against the goals. The
 * truth hand centre comes from all five true LED centres (hidden ones too), so a partial frame is
 * scored on where the hand really is.
 */
public final class Accuracy {
    /**
     * A reported hand this far (as a part of the hand's span) from the true centre was built from
     * the wrong spots: a false hand, not an inaccurate one.
     */
    static final double FALSE_HAND_OF_SPAN = 0.1;

    /**
     * Scores of one detector on one video.
     *
     * @param frames      frames in the video
     * @param fiveVisible frames where all five LEDs are visible
     * @param detected    frames where the detector reported a hand (OK or PARTIAL)
     * @param misses      frames with five LEDs visible where it reported none
     * @param falseHands  hands reported where fewer than four LEDs are visible, or far from the truth
     * @param rmsPx       hand-centre error over the detected frames, RMS, pixels (NaN if none)
     * @param p95Px       95th percentile of the same
     * @param maxPx       maximum of the same
     * @param msPerFrame  mean time of {@code detect}, milliseconds (decoding excluded)
     */
    public record Score(String video, String detector, int frames, int fiveVisible, int detected, int misses,
            int falseHands, double rmsPx, double p95Px, double maxPx, double msPerFrame) {

        public static final String HEADER = String.format(Locale.ROOT, "%-34s %-7s %6s %6s %8s %6s %6s %7s %7s %7s %8s",
                "video", "detector", "frames", "five", "detected", "misses", "false", "rms_px", "p95_px", "max_px",
                "ms/frame");

        /** True when the goals hold: RMS <= 0.25 px, max <= 1 px, no miss, no false hand. */
        public boolean meetsGoals() {
            return misses == 0 && falseHands == 0 && (detected == 0 || (rmsPx <= 0.25 && maxPx <= 1.0));
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%-34s %-8s %6d %6d %8d %6d %6d %7.3f %7.3f %7.3f %8.3f", video, detector,
                    frames, fiveVisible, detected, misses, falseHands, rmsPx, p95Px, maxPx, msPerFrame);
        }
    }

    private Accuracy() {
    }

    /** Scores detector {@code detectorName} on {@code avi}, whose truth is beside it as {@code <stem>.truth.csv}. */
    public static Score score(Path avi, String detectorName) throws IOException {
        String stem = avi.getFileName().toString().replaceFirst("\\.avi$", "");
        List<FrameTruth> truth = TruthCsv.read(avi.resolveSibling(stem + ".truth.csv"));
        List<Double> errors = new ArrayList<>();
        int five = 0;
        int detected = 0;
        int misses = 0;
        int falseHands = 0;
        long detectNs = 0;
        int k = 0;
        Mat gray = new Mat();
        try (VideoFileSource source = new VideoFileSource(avi); HandDetector detector = Detectors.create(detectorName)) {
            for (; source.read(gray); k++) {
                if (k >= truth.size()) {
                    throw new IOException(avi + ": more frames than truth rows (" + truth.size() + ")");
                }
                FrameTruth t = truth.get(k);
                long startNs = System.nanoTime();
                HandDetection d = detector.detect(gray);
                detectNs += System.nanoTime() - startNs;
                boolean hand = d.status() != TrackingStatus.LOST;
                five += t.visibleLeds() == 5 ? 1 : 0;
                if (!hand) {
                    misses += t.visibleLeds() == 5 ? 1 : 0;
                    continue;
                }
                detected++;
                double errorPx = Math.hypot(d.cxPx() - t.handCxPx(), d.cyPx() - t.handCyPx());
                errors.add(errorPx);
                if (t.visibleLeds() < 4 || errorPx > FALSE_HAND_OF_SPAN * t.spanPx()) {
                    falseHands++;
                }
            }
        } finally {
            gray.release();
        }
        double[] e = errors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return new Score(stem, detectorName, k, five, detected, misses, falseHands, rms(e), percentile(e, 0.95),
                e.length == 0 ? Double.NaN : e[e.length - 1], k == 0 ? Double.NaN : detectNs / 1e6 / k);
    }

    private static double rms(double[] e) {
        if (e.length == 0) {
            return Double.NaN;
        }
        return Math.sqrt(Arrays.stream(e).map(v -> v * v).sum() / e.length);
    }

    /** Nearest-rank percentile of sorted values. */
    private static double percentile(double[] sorted, double p) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        int rank = (int) Math.ceil(p * sorted.length);
        return sorted[Math.max(0, rank - 1)];
    }
}
