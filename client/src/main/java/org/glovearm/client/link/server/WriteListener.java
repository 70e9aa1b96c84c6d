// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

/**
 * Told when a server connection hands a line to the kernel, for latency measurements
 * ({@code LatencyRecorder}). The connection reads {@link #nowNs} just before the line's first
 * bytes go down and calls {@link #written} with that time only once the kernel took some of
 * them, so an attempt the kernel refused is never taken for a write. Both run on the writing
 * thread (for a plain link often the capture thread): keep them short and never block.
 */
public interface WriteListener {
    /** Measures nothing. */
    WriteListener NONE = new WriteListener() {
        @Override
        public long nowNs() {
            return 0;
        }

        @Override
        public void written(byte[] line, int offset, int length, long atNs) {
        }
    };

    /** The listener's own clock, read just before a line is handed to the kernel. */
    long nowNs();

    /** The kernel took (the first bytes of) {@code line}, LF included, handed over at {@code atNs}. */
    void written(byte[] line, int offset, int length, long atNs);
}
