// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.SplittableRandom;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;

/** Stage 3 in both forms: the paper's Hough circle search and the default's connected components. */
class CircleAndBlobSearchTest {
    private final BlobSearch search = new BlobSearch();
    private static final double[][] CENTRES = {{40, 60}, {80, 30}, {120, 25}, {160, 35}, {190, 55}};

    @BeforeAll
    static void load() {
        OpenCv.load();
    }

    private static Mat fiveDiscs(int radiusPx) {
        Mat bin = new Mat(120, 240, CvType.CV_8UC1, new Scalar(0));
        for (double[] c : CENTRES) {
            Imgproc.circle(bin, new Point(c[0], c[1]), radiusPx, new Scalar(255), -1);
        }
        return bin;
    }

    @Test
    void houghFindsTheFiveDiscs() {
        Mat bin = fiveDiscs(6);
        try (CircleSearch search = new CircleSearch()) {
            List<LedSpot> found = search.find(bin, 2, 12, 8);
            assertEquals(5, found.size(), found.toString());
            for (double[] c : CENTRES) {
                // Hough's whole-pixel cells: a disc centred on a whole pixel comes back within a
                // cell's diagonal of it (at the cell's middle, half a pixel off in x and y).
                assertTrue(found.stream().anyMatch(s -> Math.hypot(s.xPx() - c[0], s.yPx() - c[1]) < 0.75),
                        "no circle within 0.75 px of " + c[0] + "," + c[1] + " in " + found);
            }
        } finally {
            bin.release();
        }
    }

    @Test
    void aFrameWithoutCirclesFindsNoneAfterOneWithFive() {
        Mat discs = fiveDiscs(6);
        Mat dark = new Mat(120, 240, CvType.CV_8UC1, new Scalar(0));
        Mat line = dark.clone();
        Imgproc.line(line, new Point(10, 10), new Point(200, 100), new Scalar(255), 2);
        try (CircleSearch search = new CircleSearch()) {
            assertEquals(5, search.find(discs, 2, 12, 8).size());
            assertEquals(List.of(), search.find(dark, 2, 12, 8), "a dark frame");
            assertEquals(5, search.find(discs, 2, 12, 8).size());
            assertEquals(List.of(), search.find(line, 2, 12, 8), "a frame with a line only");
        } finally {
            discs.release();
            dark.release();
            line.release();
        }
    }

    @Test
    void blobsAreFoundOnceEachWithAreaAndFrameOffset() {
        Mat bin = fiveDiscs(4);
        try {
            List<Blob> found = blobs(bin, 100, 200, 9);
            assertEquals(5, found.size());
            for (Blob b : found) {
                assertTrue(b.x0Px() >= 100 && b.y0Px() >= 200, "offset applied: " + b);
                assertEquals(4, b.equivalentRadiusPx(), 0.5, b.toString());
                assertEquals(9, b.widthPx());
            }
        } finally {
            bin.release();
        }
    }

    @Test
    void longLinesAreNotLedsButBlurStreaksAre() {
        Mat bin = new Mat(100, 100, CvType.CV_8UC1, new Scalar(0));
        try {
            Imgproc.line(bin, new Point(5, 5), new Point(90, 8), new Scalar(255), 2);
            Imgproc.line(bin, new Point(20, 50), new Point(38, 68), new Scalar(255), 4); // a diagonal streak
            Imgproc.circle(bin, new Point(75, 85), 5, new Scalar(255), -1);
            List<Blob> found = blobs(bin, 0, 0, 9);
            assertEquals(2, found.size(), found.toString());
            assertTrue(found.stream().noneMatch(b -> b.widthPx() > 60), "the long line is dropped: " + found);
            assertFalse(BlobSearch.isRound(new Blob(0, 0, 40, 3, 100)));
        } finally {
            bin.release();
        }
    }

    @Test
    void aFrameOfNoiseGivesABoundedListOfTheLargestRegions() {
        Mat bin = new Mat(200, 200, CvType.CV_8UC1, new Scalar(0));
        SplittableRandom r = new SplittableRandom(3);
        byte[] px = new byte[200 * 200];
        for (int i = 0; i < px.length; i++) {
            px[i] = r.nextInt(40) == 0 ? (byte) 255 : 0;
        }
        bin.put(0, 0, px);
        Imgproc.circle(bin, new Point(100, 100), 6, new Scalar(255), -1);
        try {
            List<Blob> found = blobs(bin, 0, 0, 9);
            assertEquals(9, found.size());
            assertTrue(found.get(0).areaPx() > 100, "the disc comes first: " + found.get(0));
        } finally {
            bin.release();
        }
    }

    @Test
    void anEmptyImageHasNoBlobs() {
        Mat bin = new Mat(10, 10, CvType.CV_8UC1, new Scalar(0));
        Mat frame = new Mat(720, 1280, CvType.CV_8UC1, new Scalar(0));
        try {
            assertTrue(blobs(bin, 0, 0, 9).isEmpty());
            assertTrue(blobs(frame, 0, 0, 9).isEmpty(), "a dark full frame, searched in bands");
        } finally {
            bin.release();
            frame.release();
        }
    }

    /**
     * A full frame is searched in bands of rows: a region across a band's edge, one across many
     * bands, one in the last (short) band and one alone in its band are each one region, with
     * their true box and area.
     */
    @Test
    void regionsAcrossBandsOfAFullFrameAreWhole() {
        Mat bin = new Mat(721, 1280, CvType.CV_8UC1, new Scalar(0));
        int band = BlobSearch.BAND_ROWS;
        try {
            Imgproc.rectangle(bin, new Point(100, band - 2), new Point(104, band + 2), new Scalar(255), -1);
            Imgproc.rectangle(bin, new Point(300, 2 * band + 3), new Point(306, 5 * band + 3), new Scalar(255), -1);
            Imgproc.rectangle(bin, new Point(600, 718), new Point(603, 720), new Scalar(255), -1);
            Imgproc.rectangle(bin, new Point(900, 8 * band + 5), new Point(901, 8 * band + 6), new Scalar(255), -1);
            java.util.Set<Blob> expected = java.util.Set.of(new Blob(100, band - 2, 5, 5, 25),
                    new Blob(300, 2 * band + 3, 7, 3 * band + 1, 7 * (3 * band + 1)), new Blob(600, 718, 4, 3, 12),
                    new Blob(900, 8 * band + 5, 2, 2, 4));
            assertEquals(expected, new java.util.HashSet<>(blobs(bin, 0, 0, 9)));
        } finally {
            bin.release();
        }
    }

    private List<Blob> blobs(Mat bin, int offsetXPx, int offsetYPx, int maxBlobs) {
        return search.find(bin, offsetXPx, offsetYPx, maxBlobs);
    }

    @org.junit.jupiter.api.AfterEach
    void close() {
        search.close();
    }

    /**
     * Against OpenCV as the oracle: on random scenes of separate discs, ellipses, streaks and
     * speckle (no region inside another's hole), the regions and their boxes and areas are those
     * of the outer contours (8-connected) and the white pixels counted in each box.
     */
    @Test
    void regionsAreThoseOfOpenCvsOuterContours() {
        SplittableRandom r = new SplittableRandom(11);
        int compared = 0;
        for (int scene = 0; scene < 40; scene++) {
            // every fourth scene large enough to be searched in bands of rows (BlobSearch)
            boolean large = scene % 4 == 3;
            int w = large ? r.nextInt(320, 800) : r.nextInt(20, 200);
            int h = large ? r.nextInt(BlobSearch.BAND_MIN_PIXELS / 320 + 1, 500) : r.nextInt(20, 160);
            Mat grey = new Mat(h, w, CvType.CV_8UC1, new Scalar(0));
            Mat bin = new Mat();
            Mat hierarchy = new Mat();
            try {
                for (int k = 0; k < r.nextInt(1, large ? 30 : 12); k++) {
                    Point c = new Point(r.nextInt(w), r.nextInt(h));
                    int value = r.nextInt(100, 256);
                    switch (r.nextInt(3)) {
                        case 0 -> Imgproc.circle(grey, c, r.nextInt(0, 8), new Scalar(value), -1);
                        case 1 -> Imgproc.ellipse(grey, c, new org.opencv.core.Size(r.nextInt(1, 9), r.nextInt(1, 5)),
                                r.nextInt(180), 0, 360, new Scalar(value), -1);
                        default -> Imgproc.line(grey, c, new Point(r.nextInt(w), r.nextInt(h)), new Scalar(value),
                                r.nextInt(1, 3));
                    }
                }
                int level = r.nextInt(100, 256);
                byte[] px = new byte[w * h];
                grey.get(0, 0, px);
                for (int i = 0; i < px.length; i++) {
                    if (r.nextInt(large ? 30_000 : 300) == 0) { // sparse on large scenes: bands without white
                        px[i] = (byte) 255; // speckle
                    }
                }
                grey.put(0, 0, px);
                Imgproc.threshold(grey, bin, level - 1, 255, Imgproc.THRESH_BINARY);
                java.util.List<org.opencv.core.MatOfPoint> contours = new java.util.ArrayList<>();
                Imgproc.findContours(bin, contours, hierarchy, Imgproc.RETR_EXTERNAL, Imgproc.CHAIN_APPROX_SIMPLE);
                java.util.Set<Blob> expected = new java.util.HashSet<>();
                for (org.opencv.core.MatOfPoint c : contours) {
                    org.opencv.core.Rect box = Imgproc.boundingRect(c);
                    Mat inBox = bin.submat(box);
                    Blob b = new Blob(box.x + 7, box.y + 3, box.width, box.height, org.opencv.core.Core.countNonZero(inBox));
                    inBox.release();
                    c.release();
                    if (BlobSearch.isRound(b)) {
                        expected.add(b);
                    }
                }
                java.util.Set<Blob> found = new java.util.HashSet<>(search.find(bin, 7, 3, Integer.MAX_VALUE));
                if (regionInAHole(bin, contours.size())) {
                    continue; // a region in another's hole: the two searches differ by design (see BlobSearch)
                }
                compared++;
                java.util.Set<Blob> missing = new java.util.HashSet<>(expected);
                missing.removeAll(found);
                java.util.Set<Blob> extra = new java.util.HashSet<>(found);
                extra.removeAll(expected);
                assertEquals(java.util.Set.of(), missing, "missed, scene " + scene + " (" + w + "x" + h + ", level " + level + ")");
                assertEquals(java.util.Set.of(), extra, "not regions, scene " + scene + " (" + w + "x" + h + ", level " + level + ")");
            } finally {
                grey.release();
                bin.release();
                hierarchy.release();
            }
        }
        assertTrue(compared >= 30, "only " + compared + " of 40 scenes were comparable");
    }

    /** True when some white region lies inside another's hole (all contours, not only outer ones). */
    private static boolean regionInAHole(Mat bin, int outerCount) {
        java.util.List<org.opencv.core.MatOfPoint> all = new java.util.ArrayList<>();
        Mat h = new Mat();
        try {
            Imgproc.findContours(bin, all, h, Imgproc.RETR_CCOMP, Imgproc.CHAIN_APPROX_SIMPLE);
            int outerInCcomp = 0;
            for (int i = 0; i < all.size(); i++) {
                double[] link = h.get(0, i);
                if (link[3] < 0) {
                    outerInCcomp++; // a top-level (outer) border
                }
                all.get(i).release();
            }
            // RETR_CCOMP makes a region inside a hole top-level too, so it counts more outer borders.
            return outerInCcomp != outerCount;
        } finally {
            h.release();
        }
    }

    @Test
    void aRegionInsideAnothersHoleIsReportedToo() {
        Mat bin = new Mat(40, 40, CvType.CV_8UC1, new Scalar(0));
        try {
            Imgproc.circle(bin, new Point(20, 20), 12, new Scalar(255), 2); // a ring
            Imgproc.circle(bin, new Point(20, 20), 2, new Scalar(255), -1); // a dot in its hole
            List<Blob> found = blobs(bin, 0, 0, 9);
            assertEquals(2, found.size(), found.toString());
        } finally {
            bin.release();
        }
    }
}
