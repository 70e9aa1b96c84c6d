package org.glovearm.client.vision;

import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/**
 * Keeps the pixels of the stretched frame in {@code lowDn..255} as white (255), all else black:
 * the paper's Fig. 2 with {@code lowDn = 240}.
 */
public final class BrightPass {
    /** The paper's band: 240..255 of the stretched frame. */
    public static final int LOW_DN = 240;
    public static final int HIGH_DN = 255;

    private BrightPass() {
    }

    /** The paper's pass on an already stretched frame. */
    public static void apply(Mat stretched, Mat binary) {
        Core.inRange(stretched, new Scalar(LOW_DN), new Scalar(HIGH_DN), binary);
    }

    /**
     * The smallest raw value (integer DN) whose stretched value, computed as {@code convertTo}
     * computes it (single-precision {@code v * scale + shift}, rounded half to even), is at least
     * {@code lowDn}; above 255 when no pixel can pass (a flat frame). So {@code stretched >= lowDn}
     * holds exactly when {@code raw >= rawThreshold(range, lowDn)}, and the default detector never
     * writes the stretched image. Found by walking the 256 possible values: exact, and far cheaper
     * than a pass over the frame.
     */
    public static double rawThreshold(RangeStretch.Range range, int lowDn) {
        double spanDn = range.maxDn() - range.minDn();
        if (spanDn <= 0) {
            return HIGH_DN + 1;
        }
        double scale = 255.0 / spanDn;
        float a = (float) scale;
        float b = (float) (-range.minDn() * scale);
        for (int v = (int) range.minDn(); v <= HIGH_DN; v++) {
            if (Math.rint(v * a + b) >= lowDn) {
                return v;
            }
        }
        return HIGH_DN + 1;
    }
}
