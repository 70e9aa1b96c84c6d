package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint;
import org.opencv.core.Rect;
import org.opencv.imgproc.Imgproc;

/**
 * The default detector's circle search: the outer contours of the binary image's white regions
 * instead of the Hough transform. On a sparse binary frame, tracing a few borders is about ten
 * times cheaper than HoughCircles (and twenty times cheaper than labelling every pixel with
 * connected components: 12 us against 255 us on a 260x240 window here), gives every region
 * exactly once (no duplicate or grid-snapped circles) and finds LEDs of any size, down to a
 * single pixel. Only regions far too long to be a LED, even a motion-blurred one, are dropped
 * here: blur draws a LED as a streak of any direction, so a stricter shape test would lose LEDs
 * exactly when the hand moves fast. Which of the rest are the glove is decided later, by size and
 * by the hand's shape. Owns its native buffers: reuse one instance per camera and close it.
 */
public final class BlobSearch implements AutoCloseable {
    /**
     * Motion blur stretches a disc into a capsule (at 30 fps a fast hand smears a small LED over
     * five diameters); longer than this it is an edge or a line, not a LED.
     */
    static final double MAX_ASPECT_RATIO = 10.0;

    private final Mat hierarchy = new Mat();
    private final List<MatOfPoint> contours = new ArrayList<>();

    /**
     * Finds the round regions of {@code binary}, a window of the frame whose top-left pixel is
     * {@code (offsetXPx, offsetYPx)}; boxes are returned in frame pixels. A region's area is the
     * white pixels in its box (a neighbour reaching into the box counts too: the area only
     * compares sizes).
     *
     * @param maxBlobs bound on the regions returned, the largest kept (a frame full of noise
     *                 must not cost unbounded time later)
     */
    public List<Blob> find(Mat binary, int offsetXPx, int offsetYPx, int maxBlobs) {
        contours.clear();
        Imgproc.findContours(binary, contours, hierarchy, Imgproc.RETR_EXTERNAL, Imgproc.CHAIN_APPROX_SIMPLE);
        List<Blob> found = new ArrayList<>(contours.size());
        for (MatOfPoint c : contours) {
            Rect box = Imgproc.boundingRect(c);
            c.release();
            Mat inBox = binary.submat(box);
            int area = Core.countNonZero(inBox);
            inBox.release();
            Blob b = new Blob(box.x + offsetXPx, box.y + offsetYPx, box.width, box.height, area);
            if (isRound(b)) {
                found.add(b);
            }
        }
        contours.clear();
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
        hierarchy.release();
    }
}
