// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * The two measurements of the hand beyond its centre (issue 15), relative to the reference frame.
 * NaN when this frame cannot give it (no hand, no reference yet, or a needed finger hidden).
 *
 * @param rollDeg the angle of the line index to little finger in image axes (x right, y down),
 *                minus the same angle at the reference, wrapped to (-180, 180]; positive is
 *                clockwise on screen
 * @param grip    {@code d(thumb, index) / d(index, little)} over the same ratio at the reference:
 *                1 as at the reference, smaller as the thumb pinches toward the index; it does
 *                not change when the hand moves, rolls or changes its distance to the camera
 */
public record RollAndGrip(double rollDeg, double grip) {
    public static final RollAndGrip UNKNOWN = new RollAndGrip(Double.NaN, Double.NaN);

    public boolean known() {
        return !Double.isNaN(rollDeg) && !Double.isNaN(grip);
    }
}
