// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.List;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.LedSpot;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;

/**
 * Measures what {@link Calibration} judges, from a frame, the detector's result and its binary
 * image: spots in the binary image, LED radii and raw brightness, and the frame's grey range (the
 * range the detector stretches to 0..255). Owns one reusable label buffer.
 */
public final class CalibrationProbe implements AutoCloseable {
    private final Mat labels = new Mat();

    public Calibration.Observation observe(Mat gray, HandDetection d, Mat binary) {
        Core.MinMaxLocResult range = Core.minMaxLoc(gray);
        int spots = binary.empty() ? 0 : Imgproc.connectedComponents(binary, labels, 8, CvType.CV_32S) - 1;
        List<LedSpot> leds = d.leds();
        double[] radii = new double[leds.size()];
        double[] brightness = new double[leds.size()];
        for (int i = 0; i < leds.size(); i++) {
            radii[i] = leds.get(i).radiusPx();
            brightness[i] = peakNear(gray, leds.get(i));
        }
        return new Calibration.Observation(leds.size(), spots, radii, brightness, (int) range.minVal,
                (int) range.maxVal, gray.rows());
    }

    /** The brightest raw pixel in the 3x3 block around an LED's centre (a centre may fall between pixels). */
    private static double peakNear(Mat gray, LedSpot led) {
        int col = (int) Math.round(led.xPx());
        int row = (int) Math.round(led.yPx());
        double peak = 0;
        for (int r = Math.max(0, row - 1); r <= Math.min(gray.rows() - 1, row + 1); r++) {
            for (int c = Math.max(0, col - 1); c <= Math.min(gray.cols() - 1, col + 1); c++) {
                peak = Math.max(peak, gray.get(r, c)[0]);
            }
        }
        return peak;
    }

    @Override
    public void close() {
        labels.release();
    }
}
