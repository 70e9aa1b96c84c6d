// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.opencv.core.Mat;

/**
 * The paper's pipeline as printed, stage by stage: stretch, keep 240..255, Hough circles, the five
 * circles of most similar diameter, the hand centre of Fig. 4. Kept for comparison and for readers
 * of the paper; it searches the whole frame every time and has no defence against a stray light.
 */
public final class PaperDetector implements HandDetector {
    private final Mat stretched = new Mat();
    private final Mat binary = new Mat();
    private final CircleSearch circles = new CircleSearch();

    @Override
    public HandDetection detect(Mat gray) {
        HandDetector.requireGray(gray);
        RangeStretch.apply(gray, stretched);
        BrightPass.apply(stretched, binary);
        // LED radii scale with the image: about 1% of the height at arm's length.
        int maxRadius = Math.max(4, gray.rows() / 20);
        // Neighbouring fingertips are never closer than ~1/15 of the height; 1/40 merges the
        // duplicate circles Hough reports on one LED without merging two LEDs.
        List<LedSpot> found = circles.find(binary, 1, maxRadius, Math.max(4, gray.rows() / 40.0));
        List<LedSpot> five = FiveCircleChooser.choose(found);
        // Fig. 4's centre needs all five fingertips: from fewer it would jump with every LED
        // hidden, and one stray light would make a hand. The paper has no estimate of a hidden one.
        if (five.size() < FiveCircleChooser.LEDS) {
            return new HandDetection(TrackingStatus.LOST, List.copyOf(five), Double.NaN, Double.NaN, Double.NaN);
        }
        return HandDetection.of(TrackingStatus.OK, five);
    }

    @Override
    public Mat lastBinary() {
        return binary;
    }

    @Override
    public void close() {
        stretched.release();
        binary.release();
        circles.close();
    }
}
