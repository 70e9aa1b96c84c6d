package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;

/**
 * The default detector's circle search: connected components of the binary image instead of the
 * Hough transform. On a sparse binary frame one labelling pass is about ten times cheaper than
 * HoughCircles, gives every region exactly once (no duplicate or grid-snapped circles) and finds
 * LEDs of any size, down to a single pixel. Only regions far too long to be a LED, even a
 * motion-blurred one, are dropped here: blur draws a LED as a streak of any direction, so a
 * stricter shape test would lose LEDs exactly when the hand moves fast. Which of the rest are the
 * glove is decided later, by size and by the hand's shape.
 * Owns its native buffers: reuse one instance per camera and close it.
 */
public final class BlobSearch implements AutoCloseable {
    /**
     * Motion blur stretches a disc into a capsule (at 30 fps a fast hand smears a small LED over
     * five diameters); longer than this it is an edge or a line, not a LED.
     */
    static final double MAX_ASPECT_RATIO = 10.0;

    private final Mat labels = new Mat();
    private final Mat stats = new Mat();
    private final Mat centroids = new Mat();
    private int[] statBuffer = new int[0];

    /**
     * Finds the round regions of {@code binary}, a window of the frame whose top-left pixel is
     * {@code (offsetXPx, offsetYPx)}; boxes are returned in frame pixels.
     *
     * @param maxBlobs bound on the regions returned, the largest kept (a frame full of noise
     *                 must not cost unbounded time later)
     */
    public List<Blob> find(Mat binary, int offsetXPx, int offsetYPx, int maxBlobs) {
        int n = Imgproc.connectedComponentsWithStats(binary, labels, stats, centroids, 8, CvType.CV_32S);
        List<Blob> found = new ArrayList<>();
        if (n <= 1) {
            return found;
        }
        int values = n * Imgproc.CC_STAT_MAX;
        if (statBuffer.length < values) {
            statBuffer = new int[values];
        }
        stats.get(0, 0, statBuffer);
        for (int label = 1; label < n; label++) {
            int at = label * Imgproc.CC_STAT_MAX;
            Blob b = new Blob(statBuffer[at + Imgproc.CC_STAT_LEFT] + offsetXPx,
                    statBuffer[at + Imgproc.CC_STAT_TOP] + offsetYPx, statBuffer[at + Imgproc.CC_STAT_WIDTH],
                    statBuffer[at + Imgproc.CC_STAT_HEIGHT], statBuffer[at + Imgproc.CC_STAT_AREA]);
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

    /** True for regions a round light, sharp or motion-blurred, can make. */
    static boolean isRound(Blob b) {
        return b.aspectRatio() <= MAX_ASPECT_RATIO;
    }

    @Override
    public void close() {
        labels.release();
        stats.release();
        centroids.release();
    }
}
