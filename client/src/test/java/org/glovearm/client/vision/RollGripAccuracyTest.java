// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import org.glovearm.client.opencv.OpenCv;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.glovearm.client.TestVideos;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.sim.video.FrameTruth;
import org.glovearm.sim.video.SceneSpec;
import org.glovearm.sim.video.TruthCsv;
import org.glovearm.sim.video.VideoSet;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

/**
 * Issue 15's goals for roll and grip on the committed videos, the default detector feeding a
 * {@link RollGripTracker}: roll error RMS <= 0.5 deg, grip error RMS <= 0.01, and no frame of a
 * visible hand (all five LEDs seen and reported) without both values. The truth is computed from
 * the true LED centres by the same definitions, from the frame the tracker took as reference.
 */
class RollGripAccuracyTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    /** One video's roll and grip errors. */
    record PoseScore(String video, int handFrames, int withoutPose, double rollRmsDeg, double rollMaxDeg,
            double gripRms, double gripMax, double rollRangeDeg, double gripMin) {
        @Override
        public String toString() {
            return String.format(Locale.ROOT,
                    "%-26s hands %3d without %2d roll rms %.3f max %.3f deg (range %.1f) grip rms %.4f max %.4f (min %.3f)",
                    video, handFrames, withoutPose, rollRmsDeg, rollMaxDeg, rollRangeDeg, gripRms, gripMax, gripMin);
        }
    }

    static PoseScore score(Path avi) throws IOException {
        String stem = avi.getFileName().toString().replaceFirst("\\.avi$", "");
        List<FrameTruth> truth = TruthCsv.read(avi.resolveSibling(stem + ".truth.csv"));
        RollGripTracker tracker = new RollGripTracker();
        FrameTruth reference = null;
        int hands = 0;
        int without = 0;
        double rollSq = 0;
        double rollMax = 0;
        double gripSq = 0;
        double gripMax = 0;
        double rollMin = 0;
        double rollTop = 0;
        double gripMin = 1;
        int scored = 0;
        Mat gray = new Mat();
        try (VideoFileSource source = new VideoFileSource(avi); HandDetector detector = Detectors.create(Detectors.DEFAULT)) {
            for (int k = 0; source.read(gray); k++) {
                FrameTruth t = truth.get(k);
                HandDetection d = detector.detect(gray);
                boolean hadReference = tracker.hasReference();
                RollAndGrip pose = tracker.measure(d);
                if (!hadReference && tracker.hasReference()) {
                    reference = t;
                }
                if (d.status() == TrackingStatus.OK && t.visibleLeds() == 5) {
                    hands++;
                    without += pose.known() ? 0 : 1;
                }
                if (!pose.known()) {
                    continue;
                }
                double rollError = pose.rollDeg() - t.rollDegFrom(reference);
                double gripError = pose.grip() - t.gripFrom(reference);
                rollSq += rollError * rollError;
                gripSq += gripError * gripError;
                rollMax = Math.max(rollMax, Math.abs(rollError));
                gripMax = Math.max(gripMax, Math.abs(gripError));
                rollMin = Math.min(rollMin, t.rollDegFrom(reference));
                rollTop = Math.max(rollTop, t.rollDegFrom(reference));
                gripMin = Math.min(gripMin, t.gripFrom(reference));
                scored++;
            }
        } finally {
            gray.release();
        }
        return new PoseScore(stem, hands, without, Math.sqrt(rollSq / scored), rollMax, Math.sqrt(gripSq / scored),
                gripMax, rollTop - rollMin, gripMin);
    }

    @Test
    void rollAndGripMeetTheirGoalsOnEveryCommittedVideo() throws IOException {
        List<String> failures = new ArrayList<>();
        List<String> all = new ArrayList<>();
        for (SceneSpec spec : VideoSet.committed()) {
            PoseScore s = score(TestVideos.video(spec.name()));
            all.add(s.toString());
            if (s.withoutPose() > 0 || !(s.rollRmsDeg() <= 0.5) || !(s.gripRms() <= 0.01) || s.handFrames() == 0) {
                failures.add(s.toString());
            }
        }
        System.out.println(String.join("\n", all));
        assertTrue(failures.isEmpty(), String.join("\n", failures));
    }

    @Test
    void theRollAndPinchVideosReallyRollAndPinch() throws IOException {
        // A tracker that reported 0 and 1 throughout would pass the error goals on a still hand:
        // these videos move far enough that it could not.
        PoseScore roll = score(TestVideos.video("roll_320x240"));
        PoseScore pinch = score(TestVideos.video("pinch_320x240"));
        assertTrue(roll.rollRangeDeg() > 120, roll.toString());
        assertTrue(pinch.gripMin() < 0.35, pinch.toString());
        assertEquals(0, roll.withoutPose() + pinch.withoutPose());
    }
}
