// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;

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
     * The stretch and the pass in one sweep over the raw frame: {@code stretched >= lowDn} holds
     * exactly when {@code raw >= rawThreshold(range, lowDn)}, so the stretched image need not be
     * written at all. Same result as {@link RangeStretch#apply} then a pass at {@code lowDn}.
     */
    public static void applyRaw(Mat raw, RangeStretch.Range range, int lowDn, Mat binary) {
        double thresholdDn = rawThreshold(range, lowDn);
        if (thresholdDn > HIGH_DN) {
            binary.create(raw.size(), CvType.CV_8U);
            binary.setTo(new Scalar(0));
            return;
        }
        // THRESH_BINARY keeps values strictly above its level; raw values are integers.
        Imgproc.threshold(raw, binary, thresholdDn - 1, 255, Imgproc.THRESH_BINARY);
    }

    /**
     * The smallest raw value (integer DN) whose stretched value, computed as {@code convertTo}
     * computes it (single-precision {@code v * scale + shift}, rounded half to even), is at least
     * {@code lowDn}; above 255 when no pixel can pass (a flat frame). Found by walking the 256
     * possible values: exact, and far cheaper than a pass over the frame.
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
