// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;

/**
 * Opens a frame source; called again after a live source failed, so a camera that was unplugged
 * is picked up when it comes back.
 */
public interface FrameSourceFactory {
    FrameSource open() throws IOException;

    /**
     * True for a camera: failures are retried for as long as the client runs. False for a
     * recording: a failure ends the run, since retrying a broken file cannot help.
     */
    boolean live();

    /** What is opened, for log lines, e.g. {@code /dev/video0} or a file name. */
    String describe();

    /** Opens one source; what {@link #of} calls on every {@link #open()}. */
    @FunctionalInterface
    interface Opener {
        FrameSource open() throws IOException;
    }

    /** The factory every source uses: {@code opener} called anew on each open. */
    static FrameSourceFactory of(String description, boolean live, Opener opener) {
        return new FrameSourceFactory() {
            @Override
            public FrameSource open() throws IOException {
                return opener.open();
            }

            @Override
            public boolean live() {
                return live;
            }

            @Override
            public String describe() {
                return description;
            }
        };
    }
}
