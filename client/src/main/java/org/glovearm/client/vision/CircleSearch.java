// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.List;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;

/**
 * The paper's Hough transform for circles, run on the binary image. The binary image is blurred
 * first: HoughCircles works on gradients, and the hard edges of a 4 px white disc give too few
 * votes to be found otherwise (platform-notes.md).
 */
public final class CircleSearch implements AutoCloseable {
    private final Mat blurred = new Mat();
    private final Mat circles = new Mat();

    /**
     * Finds circles with radii in {@code minRadiusPx..maxRadiusPx}, centres at least
     * {@code minDistancePx} apart (closer ones are taken as the same circle).
     *
     * @return circles as LED spots, strongest first (HoughCircles' order)
     */
    public List<LedSpot> find(Mat binary, int minRadiusPx, int maxRadiusPx, double minDistancePx) {
        Imgproc.GaussianBlur(binary, blurred, new Size(5, 5), 1.5);
        // HoughCircles writes its output only when it found a circle: emptied first, a frame with
        // none would otherwise return the previous frame's circles.
        circles.release();
        Imgproc.HoughCircles(blurred, circles, Imgproc.HOUGH_GRADIENT, 1, minDistancePx,
                100, 8, minRadiusPx, maxRadiusPx);
        List<LedSpot> found = new ArrayList<>();
        float[] c = new float[3];
        for (int i = 0; i < circles.cols(); i++) {
            circles.get(0, i, c);
            // Whole-pixel accumulator cells, reported at their middle: unbiased over the sub-pixel
            // positions LEDs take (the moving generated videos: mean error within 0.06 px),
            // though a centre exactly on a whole pixel comes back half a pixel off.
            found.add(new LedSpot(c[0], c[1], c[2]));
        }
        return found;
    }

    @Override
    public void close() {
        blurred.release();
        circles.release();
    }
}
