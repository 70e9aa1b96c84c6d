package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;

/** Stage 3 in both forms: the paper's Hough circle search and the default's connected components. */
class CircleAndBlobSearchTest {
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
                assertTrue(found.stream().anyMatch(s -> Math.hypot(s.xPx() - c[0], s.yPx() - c[1]) < 1.0),
                        "no circle near " + c[0] + "," + c[1] + " in " + found);
            }
        } finally {
            bin.release();
        }
    }

    @Test
    void blobsAreFoundOnceEachWithAreaAndFrameOffset() {
        Mat bin = fiveDiscs(4);
        try (BlobSearch search = new BlobSearch()) {
            List<Blob> found = search.find(bin, 100, 200, 9);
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
        try (BlobSearch search = new BlobSearch()) {
            Imgproc.line(bin, new Point(5, 5), new Point(90, 8), new Scalar(255), 2);
            Imgproc.line(bin, new Point(20, 50), new Point(38, 68), new Scalar(255), 4); // a diagonal streak
            Imgproc.circle(bin, new Point(75, 85), 5, new Scalar(255), -1);
            List<Blob> found = search.find(bin, 0, 0, 9);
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
        try (BlobSearch search = new BlobSearch()) {
            List<Blob> found = search.find(bin, 0, 0, 9);
            assertEquals(9, found.size());
            assertTrue(found.get(0).areaPx() > 100, "the disc comes first: " + found.get(0));
        } finally {
            bin.release();
        }
    }

    @Test
    void anEmptyImageHasNoBlobs() {
        Mat bin = new Mat(10, 10, CvType.CV_8UC1, new Scalar(0));
        try (BlobSearch search = new BlobSearch()) {
            assertTrue(search.find(bin, 0, 0, 9).isEmpty());
        } finally {
            bin.release();
        }
    }
}
