// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * One connected white region of the binary image, in frame pixels: its bounding box (top-left
 * corner {@code x0Px, y0Px}, size {@code widthPx x heightPx}) and its pixel count.
 */
public record Blob(int x0Px, int y0Px, int widthPx, int heightPx, int areaPx) {
    /** Radius of the disc of the same area, pixels. */
    public double equivalentRadiusPx() {
        return Math.sqrt(areaPx / Math.PI);
    }

    /** Longer side of the bounding box over the shorter one (1 for a disc). */
    public double aspectRatio() {
        return Math.max(widthPx, heightPx) / (double) Math.min(widthPx, heightPx);
    }
}
