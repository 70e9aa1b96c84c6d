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

    private GloveModel() {
    }

    /** Writes the LED centres for {@code pose} into {@code xs} and {@code ys} (pixels). */
    public static void ledCentres(HandPose pose, double[] xs, double[] ys) {
        double c = StrictMath.cos(pose.rollRad());
        double s = StrictMath.sin(pose.rollRad());
        for (int i = 0; i < LEDS; i++) {
            double ox = OFFSET_X[i] * pose.spanPx();
            double oy = OFFSET_Y[i] * pose.spanPx();
            xs[i] = pose.cxPx() + c * ox - s * oy;
            ys[i] = pose.cyPx() + s * ox + c * oy;
        }
    }
}
