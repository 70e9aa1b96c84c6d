// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * Finds the glove in one 8-bit grey frame. A detector may keep state between frames (the hand's
 * last pose) and owns reusable native buffers: one instance per camera, closed when done.
 */
public interface HandDetector extends AutoCloseable {
    /**
     * Finds the hand in {@code gray}.
     *
     * @throws IllegalArgumentException when the frame is empty or not 8-bit single-channel
     */
    HandDetection detect(Mat gray);

    /** The binary image of the last frame (the paper's Fig. 2); valid until the next detect. */
    Mat lastBinary();

    @Override
    void close();

    /** The check every detector makes first: a frame it can read, or a clear error. */
    static void requireGray(Mat frame) {
        if (frame == null || frame.empty()) {
            throw new IllegalArgumentException("empty frame");
        }
        if (frame.type() != CvType.CV_8UC1) {
            throw new IllegalArgumentException("frame must be 8-bit grey (CV_8UC1), got " + CvType.typeToString(frame.type()));
        }
    }
}
