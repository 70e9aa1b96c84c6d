// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

/**
 * What a frame really shows, for one row of the ground-truth CSV. LED centres are at mid-exposure
 * (where a blurred streak's centroid lies), in pixels with the centre of pixel (col, row) at
 * (col, row) — the convention of OpenCV's moments.
 *
 * <p>The hand centre and z follow the evident reading of the paper's Fig. 4 (docs/vision.md):
 * centre = min + |max - min| / 2 on each axis over the five LEDs, z = mean(x_i - cx) - mean(y_i - cy).
 * They are computed from all five true centres, hidden ones included: the truth is the hand,
 * not what the camera happens to see.
 */
public record FrameTruth(int frame, double tMs, double[] ledX, double[] ledY, boolean[] ledVisible,
        double handCxPx, double handCyPx, double z, double spanPx, double rollDeg) {

    public int visibleLeds() {
        int n = 0;
        for (boolean v : ledVisible) {
            n += v ? 1 : 0;
        }
        return n;
    }

    /**
     * The angle of the line index to little finger in image axes (x right, y down), degrees in
     * (-180, 180]: {@code atan2(y_little - y_index, x_little - x_index)}. The hand's roll
     * (issue 15) is this minus the same angle in the reference frame; see {@link #rollDegFrom}.
     */
    public double indexLittleAngleDeg() {
        return Math.toDegrees(Math.atan2(ledY[LITTLE] - ledY[INDEX], ledX[LITTLE] - ledX[INDEX]));
    }

    /** {@code d(thumb, index) / d(index, little)} over the true LED centres; grip is this over the reference's. */
    public double fingerRatio() {
        return Math.hypot(ledX[THUMB] - ledX[INDEX], ledY[THUMB] - ledY[INDEX])
                / Math.hypot(ledX[LITTLE] - ledX[INDEX], ledY[LITTLE] - ledY[INDEX]);
    }

    /** True roll of this frame from {@code reference}'s, degrees wrapped to (-180, 180]. */
    public double rollDegFrom(FrameTruth reference) {
        double d = indexLittleAngleDeg() - reference.indexLittleAngleDeg();
        while (d <= -180) {
            d += 360;
        }
        while (d > 180) {
            d -= 360;
        }
        return d;
    }

    /** True grip of this frame from {@code reference}'s: 1 as at the reference, smaller pinched. */
    public double gripFrom(FrameTruth reference) {
        return fingerRatio() / reference.fingerRatio();
    }

    private static final int THUMB = 0;
    private static final int INDEX = 1;
    private static final int LITTLE = 4;

    static FrameTruth of(int frame, double tMs, double[] xs, double[] ys, boolean[] visible, HandPose pose) {
        double minX = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < xs.length; i++) {
            minX = Math.min(minX, xs[i]);
            maxX = Math.max(maxX, xs[i]);
            minY = Math.min(minY, ys[i]);
            maxY = Math.max(maxY, ys[i]);
        }
        double cx = minX + Math.abs(maxX - minX) / 2;
        double cy = minY + Math.abs(maxY - minY) / 2;
        double sum = 0;
        for (int i = 0; i < xs.length; i++) {
            sum += (xs[i] - cx) - (ys[i] - cy);
        }
        return new FrameTruth(frame, tMs, xs.clone(), ys.clone(), visible.clone(), cx, cy, sum / xs.length,
                pose.spanPx(), Math.toDegrees(pose.rollRad()));
    }
}
