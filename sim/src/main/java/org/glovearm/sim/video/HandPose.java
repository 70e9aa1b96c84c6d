// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

/**
 * Where the glove is in the image: its palm point, its size, its roll, how far the thumb is
 * pinched toward the index and how far the hand is turned away from the camera.
 *
 * @param cxPx        palm point x, pixels, image x to the right
 * @param cyPx        palm point y, pixels, image y downwards
 * @param spanPx      distance from the palm point to the middle fingertip, pixels (grows as the
 *                    hand comes closer: this is the depth cue)
 * @param rollRad     rotation of the hand in the image plane, radians, positive clockwise on screen
 * @param pinch       0 for the open hand; 1 would put the thumb's LED on the index's
 *                    ({@link GloveModel#ledCentres})
 * @param turn        0 for the palm facing the camera; 1 for the hand turned away as far as the
 *                    glove is still seen: the hand foreshortened across and the LEDs' radii
 *                    spread over 3x, thumb largest (nearest), little finger smallest
 */
public record HandPose(double cxPx, double cyPx, double spanPx, double rollRad, double pinch, double turn) {
    /** An open hand facing the camera. */
    public HandPose(double cxPx, double cyPx, double spanPx, double rollRad) {
        this(cxPx, cyPx, spanPx, rollRad, 0, 0);
    }
}
