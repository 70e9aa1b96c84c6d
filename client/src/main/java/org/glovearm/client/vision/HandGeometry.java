// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.List;

/**
 * The hand centre and z of the paper's Fig. 4, in the evident reading (docs/vision.md prints the
 * literal formulas and says why they cannot be meant as written): on each axis the centre is
 * {@code min + |max - min| / 2} over the LEDs, and {@code z = mean(x_i - cx) - mean(y_i - cy)}, a
 * term that changes as the hand rolls or the fingers spread. Pure arithmetic.
 */
public final class HandGeometry {
    private HandGeometry() {
    }

    /** Centre x, centre y and z of the LEDs; at least one LED. */
    public static HandCentre centreOf(List<LedSpot> leds) {
        if (leds.isEmpty()) {
            throw new IllegalArgumentException("no LEDs");
        }
        double minX = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (LedSpot led : leds) {
            minX = Math.min(minX, led.xPx());
            maxX = Math.max(maxX, led.xPx());
            minY = Math.min(minY, led.yPx());
            maxY = Math.max(maxY, led.yPx());
        }
        double cx = minX + Math.abs(maxX - minX) / 2;
        double cy = minY + Math.abs(maxY - minY) / 2;
        double sum = 0;
        for (LedSpot led : leds) {
            sum += (led.xPx() - cx) - (led.yPx() - cy);
        }
        return new HandCentre(cx, cy, sum / leds.size());
    }

    /** The result of {@link #centreOf}: pixels, and z in pixels. */
    public record HandCentre(double cxPx, double cyPx, double z) {
    }
}
