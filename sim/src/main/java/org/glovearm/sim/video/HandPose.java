package org.glovearm.sim.video;

/**
 * Where the glove is in the image: its palm point, its size and its roll.
 *
 * @param cxPx        palm point x, pixels, image x to the right
 * @param cyPx        palm point y, pixels, image y downwards
 * @param spanPx      distance from the palm point to the middle fingertip, pixels (grows as the
 *                    hand comes closer: this is the depth cue)
 * @param rollRad     rotation of the hand in the image plane, radians, positive clockwise on screen
 */
public record HandPose(double cxPx, double cyPx, double spanPx, double rollRad) {
}
