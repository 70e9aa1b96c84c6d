// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;
import org.opencv.core.Mat;

/**
 * Where frames come from: a recorded video here; a V4L2 webcam behind the same interface. The
 * runner that owns a source handles its errors; the vision code only ever sees frames that were
 * read whole.
 */
public interface FrameSource extends AutoCloseable {
    /**
     * Reads the next frame as 8-bit grey into {@code gray} (reallocated only when its size changes).
     *
     * @return false at the end of a recording
     * @throws IOException when the device failed (a camera unplugged)
     */
    boolean read(Mat gray) throws IOException;

    int widthPx();

    int heightPx();

    /** Nominal frame rate, frames per second. */
    double fps();

    /** Frames in a recording, or -1 for a live camera. */
    long frameCount();

    @Override
    void close();
}
