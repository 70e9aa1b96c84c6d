// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/** Stages 1 and 2: the dynamic range stretch and the 240..255 bright pass (and its one-sweep form). */
class RangeStretchAndBrightPassTest {
    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    @Test
    void stretchMapsDarkestToZeroAndBrightestTo255() {
        Mat src = new Mat(1, 3, CvType.CV_8UC1);
        Mat dst = new Mat();
        try {
            src.put(0, 0, new byte[] {40, 100, (byte) 200});
            RangeStretch.Range r = RangeStretch.apply(src, dst);
            assertEquals(40, r.minDn());
            assertEquals(200, r.maxDn());
            byte[] out = new byte[3];
            dst.get(0, 0, out);
            assertEquals(0, out[0] & 0xff);
            assertEquals(Math.round((100 - 40) * 255.0 / 160), out[1] & 0xff);
            assertEquals(255, out[2] & 0xff);
            assertEquals(r, RangeStretch.rangeOf(src));
        } finally {
            src.release();
            dst.release();
        }
    }

    @Test
    void flatFrameStretchesToBlackAndPassesNothing() {
        Mat src = new Mat(4, 4, CvType.CV_8UC1, new Scalar(255));
        Mat dst = new Mat();
        Mat bin = new Mat();
        try {
            RangeStretch.Range r = RangeStretch.apply(src, dst);
            assertEquals(0, Core.countNonZero(dst));
            BrightPass.apply(dst, bin);
            assertEquals(0, Core.countNonZero(bin));
            BrightPass.applyRaw(src, r, BrightPass.LOW_DN, bin);
            assertEquals(0, Core.countNonZero(bin), "a flat white frame holds no LED");
        } finally {
            src.release();
            dst.release();
            bin.release();
        }
    }

    @Test
    void paperPassKeeps240To255() {
        Mat stretched = new Mat(1, 256, CvType.CV_8UC1);
        Mat bin = new Mat();
        try {
            byte[] ramp = new byte[256];
            for (int v = 0; v < 256; v++) {
                ramp[v] = (byte) v;
            }
            stretched.put(0, 0, ramp);
            BrightPass.apply(stretched, bin);
            byte[] out = new byte[256];
            bin.get(0, 0, out);
            for (int v = 0; v < 256; v++) {
                assertEquals(v >= 240 ? 255 : 0, out[v] & 0xff, "value " + v);
            }
        } finally {
            stretched.release();
            bin.release();
        }
    }

    /** The one-sweep pass equals stretch-then-pass for every value, range and level. */
    @Test
    void rawPassEqualsStretchThenPass() {
        SplittableRandom rnd = new SplittableRandom(5);
        Mat src = new Mat(1, 256, CvType.CV_8UC1);
        Mat stretched = new Mat();
        Mat viaStretch = new Mat();
        Mat viaRaw = new Mat();
        try {
            for (int trial = 0; trial < 200; trial++) {
                int lo = rnd.nextInt(0, 200);
                int hi = rnd.nextInt(lo + 1, 256);
                byte[] px = new byte[256];
                for (int i = 0; i < 256; i++) {
                    px[i] = (byte) (lo + (i % (hi - lo + 1)));
                }
                src.put(0, 0, px);
                int level = rnd.nextInt(1, 256);
                RangeStretch.Range r = RangeStretch.apply(src, stretched);
                Core.inRange(stretched, new Scalar(level), new Scalar(255), viaStretch);
                BrightPass.applyRaw(src, r, level, viaRaw);
                Core.compare(viaStretch, viaRaw, viaStretch, Core.CMP_NE);
                assertEquals(0, Core.countNonZero(viaStretch), "range " + lo + ".." + hi + ", level " + level);
            }
        } finally {
            src.release();
            stretched.release();
            viaStretch.release();
            viaRaw.release();
        }
    }

    /**
     * The folding range finder against minMaxLoc: windows below its folding size and frames above
     * it, odd and even row counts, submatrices (not continuous), the extremes anywhere (also in the
     * middle row of an odd fold and in the last rows).
     */
    @Test
    void foldedRangeIsTheRangeMinMaxLocFinds() {
        SplittableRandom r = new SplittableRandom(7);
        try (RangeStretch.Finder finder = new RangeStretch.Finder()) {
            for (int trial = 0; trial < 60; trial++) {
                int w = r.nextInt(1, 1300);
                int h = trial % 3 == 0 ? r.nextInt(1, 40) : r.nextInt(RangeStretch.Finder.FOLD_MIN_PIXELS / w + 1, RangeStretch.Finder.FOLD_MIN_PIXELS / w + 800);
                Mat frame = new Mat(h + 3, w + 5, CvType.CV_8UC1);
                Core.randu(frame, 60, 200);
                Mat area = frame.submat(1, 1 + h, 2, 2 + w);
                try {
                    area.put(r.nextInt(h), r.nextInt(w), new byte[] {(byte) r.nextInt(0, 60)});
                    area.put(r.nextInt(h), r.nextInt(w), new byte[] {(byte) r.nextInt(200, 256)});
                    if (trial % 4 == 1) {
                        area.put(h / 2, r.nextInt(w), new byte[] {(byte) 255});
                    }
                    if (trial % 4 == 2) {
                        area.put(h - 1, r.nextInt(w), new byte[] {0});
                    }
                    assertEquals(RangeStretch.rangeOf(area), finder.of(area), "trial " + trial + ": " + w + "x" + h);
                } finally {
                    area.release();
                    frame.release();
                }
            }
        }
    }
}
