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
 * LEDs of any size, down to a single pixel. Regions that cannot be the image of a round LED
 * (long or ragged shapes) are dropped here; which of the rest are the glove is decided later.
 * Owns its native buffers: reuse one instance per camera and close it.
 */
public final class BlobSearch implements AutoCloseable {
    /** A disc fills pi/4 = 0.79 of its box, a blurred disc about as much; a ragged flare much less. */
    static final double MIN_FILL_RATIO = 0.4;
    /** Motion blur stretches a disc into a capsule; longer than this it is a line, not a LED. */
    static final double MAX_ASPECT_RATIO = 4.0;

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

    /** True for regions a round light (sharp or motion-blurred) can make. */
    static boolean isRound(Blob b) {
        // Regions of up to 3 pixels have no shape to judge: tiny LEDs look like this.
        return b.areaPx() <= 3 || (b.fillRatio() >= MIN_FILL_RATIO && b.aspectRatio() <= MAX_ASPECT_RATIO);
    }

    @Override
    public void close() {
        labels.release();
        stats.release();
        centroids.release();
    }
}
