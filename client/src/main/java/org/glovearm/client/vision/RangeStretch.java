// SPDX-License-Identifier: GPL-3.0-or-later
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

    /**
     * Finds a frame's range as {@link RangeStretch#apply} does, without writing a stretched image,
     * and fast on a full frame: OpenCV's {@code minMaxLoc} (as Debian builds it) also tracks where
     * the extremes lie and takes 0.4 ns a pixel, 0.35 ms for 1280x720, while element-wise
     * {@code max} and {@code min} run vectorised. So a large area is folded: its bottom rows onto
     * its top rows, keeping the larger (and, in a second image, the smaller) of each pair, until
     * a few rows remain; {@code minMaxLoc} reads those. The same values, about 4x faster on a full
     * frame (docs/benchmarks.md, "Vision"). Small areas (a tracking window) go to
     * {@code minMaxLoc} directly: there, its per-call cost is lower than a fold's calls.
     * Keeps its two scratch images: one instance per detector.
     */
    public static final class Finder implements AutoCloseable {
        /** Below this many pixels, one minMaxLoc costs less than the folds' native calls. */
        static final int FOLD_MIN_PIXELS = 100_000;
        /** Folding stops at this many rows; minMaxLoc reads them. */
        private static final int LAST_ROWS = 8;

        private final Mat maxRows = new Mat();
        private final Mat minRows = new Mat();

        /** The darkest and brightest value of {@code src} (8-bit grey). */
        public Range of(Mat src) {
            int rows = src.rows();
            if (src.total() < FOLD_MIN_PIXELS || rows <= 2 * LAST_ROWS) {
                return rangeOf(src);
            }
            int kept = rows - rows / 2;
            maxRows.create(kept, src.cols(), src.type());
            minRows.create(kept, src.cols(), src.type());
            foldInto(src, rows, maxRows, minRows);
            while (kept > LAST_ROWS) {
                int next = kept - kept / 2;
                foldInPlace(maxRows, kept, true);
                foldInPlace(minRows, kept, false);
                kept = next;
            }
            Mat top = maxRows.rowRange(0, kept);
            Mat bottom = minRows.rowRange(0, kept);
            try {
                return new Range(Core.minMaxLoc(bottom).minVal, Core.minMaxLoc(top).maxVal);
            } finally {
                top.release();
                bottom.release();
            }
        }

        /**
         * The first fold, from {@code src} into the scratch images: row i and row
         * {@code rows - half + i} of src make row i (i < half); an odd middle row is copied.
         */
        private static void foldInto(Mat src, int rows, Mat max, Mat min) {
            int half = rows / 2;
            Mat top = src.rowRange(0, half);
            Mat bottom = src.rowRange(rows - half, rows);
            Mat maxTop = max.rowRange(0, half);
            Mat minTop = min.rowRange(0, half);
            try {
                Core.max(top, bottom, maxTop);
                Core.min(top, bottom, minTop);
                if (rows % 2 == 1) {
                    copyRow(src, half, max, half);
                    copyRow(src, half, min, half);
                }
            } finally {
                top.release();
                bottom.release();
                maxTop.release();
                minTop.release();
            }
        }

        /** Folds the first {@code rows} rows of a scratch image onto its first rows - rows / 2. */
        private static void foldInPlace(Mat scratch, int rows, boolean keepMax) {
            int half = rows / 2;
            Mat top = scratch.rowRange(0, half);
            Mat bottom = scratch.rowRange(rows - half, rows);
            try {
                if (keepMax) {
                    Core.max(top, bottom, top);
                } else {
                    Core.min(top, bottom, top);
                }
                // An odd middle row (index half) is already where it is kept.
            } finally {
                top.release();
                bottom.release();
            }
        }

        private static void copyRow(Mat src, int srcRow, Mat dst, int dstRow) {
            Mat from = src.row(srcRow);
            Mat to = dst.row(dstRow);
            try {
                from.copyTo(to);
            } finally {
                from.release();
                to.release();
            }
        }

        @Override
        public void close() {
            maxRows.release();
            minRows.release();
        }
    }
}
