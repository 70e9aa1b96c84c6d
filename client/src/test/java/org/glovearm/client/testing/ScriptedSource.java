// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.io.IOException;
import org.glovearm.client.capture.FrameSource;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/**
 * A frame source twin: delivers {@code frames} small grey frames, then either ends (a recording)
 * or throws like an unplugged camera. Each frame's pixels hold its number, so tests can tell them
 * apart.
 */
public final class ScriptedSource implements FrameSource {
    private final int frames;
    private final boolean failAtEnd;
    private final double fps;
    private int delivered;
    private boolean closed;

    public ScriptedSource(int frames, boolean failAtEnd, double fps) {
        this.frames = frames;
        this.failAtEnd = failAtEnd;
        this.fps = fps;
    }

    @Override
    public boolean read(Mat gray) throws IOException {
        if (closed) {
            throw new IOException("read after close");
        }
        if (delivered == frames) {
            if (failAtEnd) {
                throw new IOException("device unplugged");
            }
            return false;
        }
        gray.create(4, 4, CvType.CV_8UC1);
        gray.setTo(new Scalar(delivered++));
        return true;
    }

    public boolean closed() {
        return closed;
    }

    @Override
    public int widthPx() {
        return 4;
    }

    @Override
    public int heightPx() {
        return 4;
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public long frameCount() {
        return failAtEnd ? -1 : frames;
    }

    @Override
    public void close() {
        closed = true;
    }
}
