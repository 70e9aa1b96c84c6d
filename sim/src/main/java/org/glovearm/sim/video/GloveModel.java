// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

/**
 * The five fingertip LEDs of an open right hand, palm towards the camera, fingers up, as offsets
 * from the palm point in units of the hand's span (palm point to middle fingertip). Numbers are
 * from an adult hand (thumb out to the side and lower, little finger shortest).
 */
public final class GloveModel {
    /** LED order everywhere in the project: thumb, index, middle, ring, little. */
    public static final int LEDS = 5;

    private static final double[] OFFSET_X = {-0.95, -0.42, 0.0, 0.38, 0.72};
    private static final double[] OFFSET_Y = {-0.18, -0.88, -1.0, -0.90, -0.66};
    /** Each LED's radius at full turn, relative to its radius facing the camera: 3x from thumb to little. */
    private static final double[] TURNED_RADIUS = {1.5, 1.2, 1.0, 0.75, 0.5};
    /** Width of the hand at full turn, relative to facing the camera (cos 53 degrees). */
    private static final double TURNED_WIDTH = 0.6;
    /** The thumb index of {@link #ledCentres}'s order, and the finger it pinches toward. */
    private static final int THUMB = 0;
    private static final int INDEX = 1;

    private GloveModel() {
    }

    /** Writes the LED centres for {@code pose} into {@code xs} and {@code ys} (pixels). */
    public static void ledCentres(HandPose pose, double[] xs, double[] ys) {
        double c = StrictMath.cos(pose.rollRad());
        double s = StrictMath.sin(pose.rollRad());
        for (int i = 0; i < LEDS; i++) {
            double ox = OFFSET_X[i];
            double oy = OFFSET_Y[i];
            if (i == THUMB && pose.pinch() != 0) {
                // The thumb's tip moves straight toward the index's: the pinch that picks a thing up.
                ox += (OFFSET_X[INDEX] - ox) * pose.pinch();
                oy += (OFFSET_Y[INDEX] - oy) * pose.pinch();
            }
            if (pose.turn() != 0) {
                ox *= 1 + (TURNED_WIDTH - 1) * pose.turn();
            }
            ox *= pose.spanPx();
            oy *= pose.spanPx();
            xs[i] = pose.cxPx() + c * ox - s * oy;
            ys[i] = pose.cyPx() + s * ox + c * oy;
        }
    }

    /** LED {@code led}'s radius for {@code pose}, relative to the radius of a LED facing the camera. */
    public static double radiusScale(HandPose pose, int led) {
        return 1 + (TURNED_RADIUS[led] - 1) * pose.turn();
    }
}
