package org.glovearm.client.vision;

import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/** Keeps the pixels of the stretched frame in 240..255 as white (255), all else black: the paper's Fig. 2. */
public final class BrightPass {
    public static final int LOW_DN = 240;
    public static final int HIGH_DN = 255;

    private BrightPass() {
    }

    public static void apply(Mat stretched, Mat binary) {
        Core.inRange(stretched, new Scalar(LOW_DN), new Scalar(HIGH_DN), binary);
    }
}
