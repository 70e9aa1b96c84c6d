// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;
import org.glovearm.client.base.Clock;
import org.opencv.core.Mat;

/**
 * Delivers a recording's frames at the recording's own frame rate, as a camera would: frame k is
 * handed out no earlier than {@code k / fps} seconds after the first. Reading is not delayed when
 * the reader is late, so a slow consumer never falls further behind.
 */
public final class PacedSource implements FrameSource {
    private final FrameSource inner;
    private final Clock clock;
    private final long periodNs;
    private long startNs;
    private long delivered;

    public PacedSource(FrameSource inner, Clock clock) {
        this.inner = inner;
        this.clock = clock;
        this.periodNs = Math.round(1e9 / inner.fps());
    }

    @Override
    public boolean read(Mat gray) throws IOException {
        if (delivered == 0) {
            startNs = clock.nowNs();
        } else {
            try {
                clock.sleepNs(startNs + delivered * periodNs - clock.nowNs());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IOException("interrupted while pacing the replay", e);
            }
        }
        boolean ok = inner.read(gray);
        if (ok) {
            delivered++;
        }
        return ok;
    }

    @Override
    public int widthPx() {
        return inner.widthPx();
    }

    @Override
    public int heightPx() {
        return inner.heightPx();
    }

    @Override
    public double fps() {
        return inner.fps();
    }

    @Override
    public long frameCount() {
        return inner.frameCount();
    }

    @Override
    public void close() {
        inner.close();
    }
}
