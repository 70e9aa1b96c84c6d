package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/**
 * The default detector's circle search: the 8-connected regions of the bright pixels (at or above
 * a level) of a grey window of the frame, instead of the Hough transform. It gives every region
 * exactly once (no duplicate or grid-snapped circles) and finds LEDs of any size, down to a single
 * pixel. Only regions far too long to be a LED, even a motion-blurred one, are dropped here: blur
 * draws a LED as a streak of any direction, so a stricter shape test would lose LEDs exactly when
 * the hand moves fast. Which of the rest are the glove is decided later, by size and by the
 * hand's shape.
 *
 * <p>Pure Java over a copy of the window that the detector takes with one native call: OpenCV's
 * contour tracing needed several native calls and objects per region, and on a machine where the
 * 30 fps loop finds its caches cold each frame that cost about 100 us a frame against about 15 us
 * back to back (docs/benchmarks.md, "Client application"). Only the few bright pixels are
 * visited twice; the rest are read once. A region inside a hole of another is reported as a
 * region of its own (contour tracing of outer borders skipped it): an LED's disc has no hole.
 * Keeps its work arrays between frames: one instance per camera.
 */
public final class BlobSearch {
    /**
     * Motion blur stretches a disc into a capsule (at 30 fps a fast hand smears a small LED over
     * five diameters); longer than this it is an edge or a line, not a LED.
     */
    static final double MAX_ASPECT_RATIO = 10.0;

    /** 1 for a bright pixel already given to a region; cleared for each window. */
    private byte[] taken = new byte[0];
    /** Flood-fill stack of pixel indices; a region can be the whole window. */
    private int[] stack = new int[0];

    /**
     * Finds the round bright regions of {@code pixels}, a {@code widthPx x heightPx} window of
     * the frame stored row by row, whose top-left pixel is {@code (offsetXPx, offsetYPx)} in the
     * frame; boxes are returned in frame pixels. A pixel is bright when its value (unsigned) is at
     * least {@code levelDn}. A region's area is the bright pixels in its box (a neighbour reaching
     * into the box counts too: the area only compares sizes).
     *
     * @param maxBlobs bound on the regions returned, the largest kept (a frame full of noise
     *                 must not cost unbounded time later)
     */
    public List<Blob> find(byte[] pixels, int widthPx, int heightPx, int levelDn, int offsetXPx, int offsetYPx,
            int maxBlobs) {
        int n = widthPx * heightPx;
        if (pixels.length < n) {
            throw new IllegalArgumentException(pixels.length + " pixels for a " + widthPx + "x" + heightPx + " window");
        }
        if (taken.length < n) {
            taken = new byte[n];
            stack = new int[n];
        } else {
            Arrays.fill(taken, 0, n, (byte) 0);
        }
        List<int[]> boxes = new ArrayList<>();
        for (int p = 0; p < n; p++) {
            if (taken[p] == 0 && (pixels[p] & 0xff) >= levelDn) {
                boxes.add(fill(pixels, widthPx, heightPx, levelDn, p));
            }
        }
        List<Blob> found = new ArrayList<>(boxes.size());
        for (int[] box : boxes) {
            Blob b = new Blob(box[0] + offsetXPx, box[1] + offsetYPx, box[2] - box[0] + 1, box[3] - box[1] + 1,
                    brightIn(pixels, widthPx, levelDn, box));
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

    /** Takes the region of bright pixel {@code seed}; returns its box {x0, y0, x1, y1}, inclusive. */
    private int[] fill(byte[] pixels, int widthPx, int heightPx, int levelDn, int seed) {
        int x0 = widthPx;
        int y0 = heightPx;
        int x1 = -1;
        int y1 = -1;
        int top = 0;
        stack[top++] = seed;
        taken[seed] = 1;
        while (top > 0) {
            int p = stack[--top];
            int y = p / widthPx;
            int x = p - y * widthPx;
            x0 = Math.min(x0, x);
            x1 = Math.max(x1, x);
            y0 = Math.min(y0, y);
            y1 = Math.max(y1, y);
            for (int ny = Math.max(0, y - 1); ny <= Math.min(heightPx - 1, y + 1); ny++) {
                for (int nx = Math.max(0, x - 1); nx <= Math.min(widthPx - 1, x + 1); nx++) {
                    int q = ny * widthPx + nx;
                    if (taken[q] == 0 && (pixels[q] & 0xff) >= levelDn) {
                        taken[q] = 1;
                        stack[top++] = q;
                    }
                }
            }
        }
        return new int[] {x0, y0, x1, y1};
    }

    /** The bright pixels in {@code box} {x0, y0, x1, y1}. */
    private static int brightIn(byte[] pixels, int widthPx, int levelDn, int[] box) {
        int count = 0;
        for (int y = box[1]; y <= box[3]; y++) {
            int row = y * widthPx;
            for (int x = box[0]; x <= box[2]; x++) {
                if ((pixels[row + x] & 0xff) >= levelDn) {
                    count++;
                }
            }
        }
        return count;
    }

    /** True for regions a round light, sharp or motion-blurred, can make. */
    static boolean isRound(Blob b) {
        return b.aspectRatio() <= MAX_ASPECT_RATIO;
    }
}
