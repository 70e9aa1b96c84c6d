package org.glovearm.client.vision;

import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * The paper's dynamic "high-pass" stage: each frame's darkest pixel becomes 0 and its brightest
 * 255, so the fixed 240..255 band that follows adapts to the light of the scene.
 */
public final class RangeStretch {
    /** The frame's range, in DN; a flat frame has min == max. */
    public record Range(double minDn, double maxDn) {
    }

    private RangeStretch() {
    }

    /** The darkest and brightest value of {@code src} (8-bit grey), without writing a stretched image. */
    public static Range rangeOf(Mat src) {
        Core.MinMaxLocResult mm = Core.minMaxLoc(src);
        return new Range(mm.minVal, mm.maxVal);
    }

    /** Stretches {@code src} (8-bit grey) into {@code dst}; returns the range it found. */
    public static Range apply(Mat src, Mat dst) {
        Core.MinMaxLocResult mm = Core.minMaxLoc(src);
        double span = mm.maxVal - mm.minVal;
        if (span <= 0) {
            // A flat frame carries no light to find: map it to black rather than divide by zero.
            src.convertTo(dst, CvType.CV_8U, 0, 0);
        } else {
            double scale = 255.0 / span;
            src.convertTo(dst, CvType.CV_8U, scale, -mm.minVal * scale);
        }
        return new Range(mm.minVal, mm.maxVal);
    }
}
