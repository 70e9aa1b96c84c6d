// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.TestVideos;
import org.glovearm.client.bench.Accuracy;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.sim.video.GenerateVideos;
import org.glovearm.sim.video.SceneSpec;
import org.glovearm.sim.video.VideoSet;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The accuracy goals for the default detector on every generated video, the committed
 * ones and the extended set rendered here (larger frames at half length): hand-centre RMS
 * <= 0.25 px, max <= 1 px, no miss where five LEDs are visible, no false hand. About 10 s, most of
 * it rendering and JPEG-encoding the extended videos.
 */
class VideoAccuracyTest {
    @TempDir
    static Path generated;

    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    @Test
    void defaultDetectorMeetsEveryGoalOnEveryVideo() throws IOException {
        List<Path> videos = new ArrayList<>();
        for (SceneSpec spec : VideoSet.committed()) {
            videos.add(TestVideos.video(spec.name()));
        }
        for (SceneSpec spec : VideoSet.extended()) {
            // Larger frames at half length keep the test quick (the accuracy command runs them
            // whole); 320x240 ones stay whole, since STEPS only starts moving after one second.
            boolean small = spec.widthPx() * spec.heightPx() <= 320 * 240;
            videos.add(GenerateVideos.write(small ? spec : spec.withFrames(spec.frames() / 2), generated));
        }
        List<String> failures = new ArrayList<>();
        for (Path avi : videos) {
            Accuracy.Score s = Accuracy.score(avi, Detectors.DEFAULT);
            assertTrue(s.frames() > 0, avi + " decoded no frame");
            if (!s.meetsGoals() || s.detected() < s.fiveVisible()) {
                failures.add(s.toString());
            }
        }
        assertTrue(failures.isEmpty(), Accuracy.Score.HEADER + "\n" + String.join("\n", failures));
    }

    @Test
    void paperDetectorIsFooledByTheStraySpotWhereTheDefaultIsNot() throws IOException {
        Path stray = TestVideos.video("circle_640x480_stray");
        Accuracy.Score paper = Accuracy.score(stray, Detectors.PAPER);
        Accuracy.Score robust = Accuracy.score(stray, Detectors.DEFAULT);
        assertTrue(paper.falseHands() > 0, paper.toString());
        assertTrue(robust.falseHands() == 0 && robust.meetsGoals(), robust.toString());
    }
}
