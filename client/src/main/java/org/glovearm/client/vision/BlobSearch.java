// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;

/**
 * The default detector's circle search: the 8-connected white regions of the binary image instead
 * of the Hough transform. It gives every region exactly once (no duplicate or grid-snapped
 * circles) and finds LEDs of any size, down to a single pixel. Only regions far too long to be a
 * LED, even a motion-blurred one, are dropped here: blur draws a LED as a streak of any direction,
 * so a stricter shape test would lose LEDs exactly when the hand moves fast. Which of the rest are
 * the glove is decided later, by size and by the hand's shape.
 *
 * <p>How: OpenCV lists the white pixels ({@code findNonZero}, a vectorised sweep), and the
 * regions are joined in Java over that short list (a frame of LEDs has a few hundred white pixels
 * among hundreds of thousands). Two native calls a frame, whatever the number of regions: the
 * contour tracing used before needed several native calls and objects per region, which on a
 * 30 fps loop that finds its caches cold at every frame cost about 100 us a frame
 * (docs/benchmarks.md). The regions, boxes and areas are those of OpenCV's outer contours (a
 * test keeps them equal), except that a region inside another region's hole is reported too;
 * a LED's disc has no hole. Keeps its work arrays between frames: one instance per camera.
 */
public final class BlobSearch implements AutoCloseable {
    /**
     * Motion blur stretches a disc into a capsule (at 30 fps a fast hand smears a small LED over
     * five diameters); longer than this it is an edge or a line, not a LED.
     */
    static final double MAX_ASPECT_RATIO = 10.0;

    /** Above this many pixels, bands of rows are counted before white pixels are listed. */
    static final int BAND_MIN_PIXELS = 100_000;
    /** Rows per counted band: about one LED's height at 1280x720. */
    static final int BAND_ROWS = 16;

    private final Mat whitePoints = new Mat();
    /** findNonZero's output for one run of bands, before it is shifted into {@link #xy}. */
    private int[] readBuffer = new int[0];
    /** x, y of each white pixel, row by row (as findNonZero lists them). */
    private int[] xy = new int[0];
    /** Union-find parent of each white pixel. */
    private int[] parent = new int[0];
    /** For a region's first pixel (its root), the index of its box. */
    private int[] boxOfRoot = new int[0];

    /**
     * Finds the connected white regions of {@code binary} whose box is not a streak or a line
     * (aspect ratio at most {@link #MAX_ASPECT_RATIO}; roundness proper is judged later), a window of the frame whose top-left pixel is
     * {@code (offsetXPx, offsetYPx)}; boxes are returned in frame pixels. A region's area is the
     * white pixels in its box (a neighbour reaching into the box counts too: the area only
     * compares sizes).
     *
     * @param maxBlobs bound on the regions returned, the largest kept (a frame full of noise
     *                 must not cost unbounded time later)
     */
    public List<Blob> find(Mat binary, int offsetXPx, int offsetYPx, int maxBlobs) {
        int n = readWhitePixels(binary);
        join(n);
        List<int[]> boxes = boxes(n);
        List<Blob> found = new ArrayList<>(boxes.size());
        for (int[] box : boxes) {
            Blob b = new Blob(box[0] + offsetXPx, box[1] + offsetYPx, box[2] - box[0] + 1, box[3] - box[1] + 1,
                    whiteIn(box, n));
            if (isRound(b)) {
                found.add(b);
            }
        }
        if (found.size() > maxBlobs) {
            found.sort(Comparator.comparingInt(Blob::areaPx).reversed());
            return new ArrayList<>(found.subList(0, maxBlobs));
        }
        return found;
    }

    /**
     * Lists the white pixels into {@link #xy}, row by row; returns how many. On a large image
     * (a full frame) OpenCV's {@code findNonZero} is a scalar loop, 0.3 ns a pixel, while
     * {@code countNonZero} is vectorised: bands of rows are counted first and only runs of bands
     * that hold white are listed (about a fifth of a frame with a hand in it, none of a dark
     * one). A region never spans two runs: the bands it touches all hold white.
     */
    private int readWhitePixels(Mat binary) {
        int rows = binary.rows();
        if (binary.total() < BAND_MIN_PIXELS) {
            return appendWhite(binary, 0, rows, 0);
        }
        int n = 0;
        int runStart = -1;
        for (int y0 = 0; y0 < rows; y0 += BAND_ROWS) {
            int y1 = Math.min(rows, y0 + BAND_ROWS);
            Mat band = binary.rowRange(y0, y1);
            boolean white = Core.countNonZero(band) > 0;
            band.release();
            if (white && runStart < 0) {
                runStart = y0;
            } else if (!white && runStart >= 0) {
                n = appendWhite(binary, runStart, y0, n);
                runStart = -1;
            }
        }
        return runStart >= 0 ? appendWhite(binary, runStart, rows, n) : n;
    }

    /** Appends the white pixels of rows [y0, y1) to {@link #xy} after the first n; returns the new count. */
    private int appendWhite(Mat binary, int y0, int y1, int n) {
        boolean all = y0 == 0 && y1 == binary.rows();
        Mat rows = all ? binary : binary.rowRange(y0, y1);
        try {
            Core.findNonZero(rows, whitePoints);
        } finally {
            if (!all) {
                rows.release();
            }
        }
        int added = whitePoints.rows();
        int total = n + added;
        if (xy.length < 2 * total) {
            xy = java.util.Arrays.copyOf(xy, 2 * total);
            parent = new int[total];
            boxOfRoot = new int[total];
        }
        if (added > 0 && n == 0 && y0 == 0) {
            whitePoints.get(0, 0, xy); // already row by row, in frame rows
        } else if (added > 0) {
            if (readBuffer.length < 2 * added) {
                readBuffer = new int[2 * added];
            }
            whitePoints.get(0, 0, readBuffer);
            for (int i = 0; i < added; i++) {
                xy[2 * (n + i)] = readBuffer[2 * i];
                xy[2 * (n + i) + 1] = readBuffer[2 * i + 1] + y0;
            }
        }
        return total;
    }

    /** Joins each white pixel with its white neighbours to the left and in the row above. */
    private void join(int n) {
        int rowStart = 0; // first pixel of this row
        int aboveStart = 0; // first pixel of the row above, if it is y - 1
        int aboveEnd = 0;
        for (int i = 0; i < n; i++) {
            parent[i] = i;
            int x = xy[2 * i];
            int y = xy[2 * i + 1];
            if (i > 0 && xy[2 * i - 1] != y) { // a new row; the last one is above it only if it is y - 1
                aboveStart = xy[2 * i - 1] == y - 1 ? rowStart : i;
                aboveEnd = i;
                rowStart = i;
            }
            if (i > rowStart && xy[2 * i - 2] == x - 1) {
                union(i, i - 1);
            }
            for (int j = firstAtOrAfter(aboveStart, aboveEnd, x - 1); j < aboveEnd && xy[2 * j] <= x + 1; j++) {
                union(i, j);
            }
        }
    }

    /** The first pixel in [from, to) of one row whose x is at least {@code x}. */
    private int firstAtOrAfter(int from, int to, int x) {
        int lo = from;
        int hi = to;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (xy[2 * mid] < x) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    private int root(int i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]]; // path halving keeps the trees flat
            i = parent[i];
        }
        return i;
    }

    private void union(int a, int b) {
        int ra = root(a);
        int rb = root(b);
        if (ra != rb) {
            parent[Math.max(ra, rb)] = Math.min(ra, rb);
        }
    }

    /** Each region's box {x0, y0, x1, y1} (inclusive), in the order of its first pixel. */
    private List<int[]> boxes(int n) {
        List<int[]> boxes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            int r = root(i);
            int x = xy[2 * i];
            int y = xy[2 * i + 1];
            if (r == i) {
                boxOfRoot[i] = boxes.size();
                boxes.add(new int[] {x, y, x, y});
            } else {
                int[] box = boxes.get(boxOfRoot[r]);
                box[0] = Math.min(box[0], x);
                box[2] = Math.max(box[2], x);
                box[3] = Math.max(box[3], y);
            }
        }
        return boxes;
    }

    /** The white pixels inside {@code box}, any region's. */
    private int whiteIn(int[] box, int n) {
        int count = 0;
        for (int i = firstRowAtOrAfter(n, box[1]); i < n && xy[2 * i + 1] <= box[3]; i++) {
            int x = xy[2 * i];
            if (x >= box[0] && x <= box[2]) {
                count++;
            }
        }
        return count;
    }

    /** The first white pixel whose row is at least {@code y}. */
    private int firstRowAtOrAfter(int n, int y) {
        int lo = 0;
        int hi = n;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (xy[2 * mid + 1] < y) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** True for regions a round light, sharp or motion-blurred, can make. */
    static boolean isRound(Blob b) {
        return b.aspectRatio() <= MAX_ASPECT_RATIO;
    }

    @Override
    public void close() {
        whitePoints.release();
    }
}
