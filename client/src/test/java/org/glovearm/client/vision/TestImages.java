// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.SplittableRandom;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/** Small synthetic grey images for the stage tests: a background, soft-edged saturating LEDs, noise. */
final class TestImages {
    private final int widthPx;
    private final int heightPx;
    private final double[] light;

    TestImages(int widthPx, int heightPx) {
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.light = new double[widthPx * heightPx];
    }

    /** Ambient level plus a left-to-right gradient, DN. */
    TestImages background(double levelDn, double gradientDn) {
        for (int row = 0; row < heightPx; row++) {
            for (int col = 0; col < widthPx; col++) {
                light[row * widthPx + col] += levelDn + gradientDn * col / (widthPx - 1.0);
            }
        }
        return this;
    }

    /** A LED: a disc of {@code radiusPx} with a 0.45 px soft edge, peak {@code peakDn} (over 255 saturates). */
    TestImages led(double xPx, double yPx, double radiusPx, double peakDn) {
        int reach = (int) Math.ceil(radiusPx + 4);
        for (int row = Math.max(0, (int) yPx - reach); row <= Math.min(heightPx - 1, (int) yPx + reach); row++) {
            for (int col = Math.max(0, (int) xPx - reach); col <= Math.min(widthPx - 1, (int) xPx + reach); col++) {
                double sum = 0;
                for (int s = 0; s < 16; s++) {
                    double dx = col - 0.375 + 0.25 * (s % 4) - xPx;
                    double dy = row - 0.375 + 0.25 * (s / 4) - yPx;
                    sum += 1 / (1 + Math.exp((Math.hypot(dx, dy) - radiusPx) / 0.45));
                }
                light[row * widthPx + col] += peakDn * sum / 16;
            }
        }
        return this;
    }

    /** Gaussian noise of {@code sigmaDn}, seeded. */
    TestImages noise(double sigmaDn, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        for (int i = 0; i < light.length; i++) {
            light[i] += sigmaDn * r.nextGaussian();
        }
        return this;
    }

    /** The image as an 8-bit Mat (clipped, rounded); the caller releases it. */
    Mat toMat() {
        byte[] px = new byte[light.length];
        for (int i = 0; i < px.length; i++) {
            px[i] = (byte) Math.max(0, Math.min(255, (int) Math.round(light[i])));
        }
        Mat m = new Mat(heightPx, widthPx, CvType.CV_8UC1);
        m.put(0, 0, px);
        return m;
    }
}
