// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * Real IR-marker footage made by others (../shared/real-footage/, not part of the project; see
 * its README): a PS3 Eye video of three markers and a still of five. There is no ground truth;
 * the detector must find exactly the markers that are there, and never make a hand of three.
 * Skipped where the footage is absent.
 */
class RealFootageTest {
    /** Frames checked: enough to cover the body's motion at 50 fps, few enough to stay fast. */
    private static final int VIDEO_FRAMES = 400;

    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    /**
     * The footage folder: {@code -Dglovearm.real.footage=DIR} if given, else {@code ../shared/real-footage}
     * beside the repository, or one level further up for a git worktree kept in a subfolder.
     */
    private static Path footage(String file) {
        String override = System.getProperty("glovearm.real.footage");
        Path root = Path.of(System.getProperty("glovearm.repo.root", ".")).toAbsolutePath();
        List<Path> dirs = override != null ? List.of(Path.of(override))
                : List.of(root.resolve("../shared/real-footage"), root.resolve("../../shared/real-footage"));
        for (Path dir : dirs) {
            Path p = dir.resolve(file).normalize();
            if (Files.isReadable(p)) {
                return p;
            }
        }
        assumeTrue(false, "real IR footage (not part of the project) absent: " + file + " is in none of " + dirs
                + "; to run these tests, put the footage there or run `mvn -pl client test -Dtest=RealFootageTest"
                + " -Dglovearm.real.footage=DIR`");
        throw new AssertionError("unreachable");
    }

    @Test
    void threeMarkersFrameAfterFrameAndNeverAHand() throws IOException {
        Path video = footage("Stereo_6DOF_Tracker__output_left_new.avi");
        Mat gray = new Mat();
        int frames = 0;
        try (VideoFileSource source = new VideoFileSource(video);
             HandDetector detector = Detectors.create(Detectors.DEFAULT)) {
            while (frames < VIDEO_FRAMES && source.read(gray)) {
                HandDetection d = detector.detect(gray);
                assertEquals(3, d.leds().size(), "markers found in frame " + frames + ": " + d.leds());
                assertEquals(TrackingStatus.LOST, d.status(), "a hand made of three markers in frame " + frames);
                assertTrue(Double.isNaN(d.cxPx()), "a hand centre reported in frame " + frames);
                frames++;
            }
        } finally {
            gray.release();
        }
        assertEquals(VIDEO_FRAMES, frames, "the video is shorter than expected");
    }

    @Test
    void fiveMarkersInTheStillMakeAHand() {
        Path still = footage("Stereo_6DOF_Tracker__image.jpg");
        Mat gray = Imgcodecs.imread(still.toString(), Imgcodecs.IMREAD_GRAYSCALE);
        try (HandDetector detector = Detectors.create(Detectors.DEFAULT)) {
            assertTrue(!gray.empty(), "could not decode " + still);
            HandDetection d = detector.detect(gray);
            assertEquals(5, d.leds().size(), "markers found: " + d.leds());
            assertEquals(TrackingStatus.OK, d.status());
        } finally {
            gray.release();
        }
    }
}
