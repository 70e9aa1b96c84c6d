package org.glovearm.client.vision;

import org.opencv.core.Mat;

/**
 * Finds the glove in one 8-bit grey frame. A detector may keep state between frames (the hand's
 * last pose) and owns reusable native buffers: one instance per camera, closed when done.
 */
public interface HandDetector extends AutoCloseable {
    HandDetection detect(Mat gray);

    /** The binary image of the last frame (the paper's Fig. 2); valid until the next detect. */
    Mat lastBinary();

    @Override
    void close();
}
