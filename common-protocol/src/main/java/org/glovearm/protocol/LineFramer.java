// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.function.Consumer;
import java.util.function.LongConsumer;

/**
 * Cuts a byte stream into LF-terminated lines with a hard length limit, for every line-based
 * link (serial and TCP). Bytes may arrive in any chunks: a line split over many reads, or many
 * lines in one read, come out the same.
 *
 * <p>A line longer than the limit is not buffered: the framer reports it once through
 * {@link Sink#onOverflow} and drops bytes up to the next LF, so a hostile peer cannot make it
 * grow. A trailing CR is removed. Not thread-safe: one framer per connection, fed from one thread.
 */
public final class LineFramer {
    /** Receives what the framer cuts out. */
    public interface Sink {
        /** A complete line, without LF or trailing CR. Bytes are read as ISO-8859-1. */
        void onLine(String line);

        /** A line exceeded the limit; {@code droppedBytes} counts what was dropped of it. */
        void onOverflow(long droppedBytes);

        /** A sink made of two callbacks, for readers that only pass lines and overflows on. */
        static Sink of(Consumer<String> onLine, LongConsumer onOverflow) {
            return new Sink() {
                @Override
                public void onLine(String line) {
                    onLine.accept(line);
                }

                @Override
                public void onOverflow(long droppedBytes) {
                    onOverflow.accept(droppedBytes);
                }
            };
        }
    }

    private final int maxLineBytes;
    private final byte[] buffer;
    private int length;
    private boolean discarding;
    private long discarded;

    /** @param maxLineBytes longest line accepted, terminator excluded */
    public LineFramer(int maxLineBytes) {
        if (maxLineBytes < 1) {
            throw new IllegalArgumentException("maxLineBytes must be positive: " + maxLineBytes);
        }
        this.maxLineBytes = maxLineBytes;
        this.buffer = new byte[maxLineBytes + 1]; // room for a CR before the LF
    }

    /** Feeds a chunk; calls the sink for each line or overflow it completes. */
    public void feed(byte[] bytes, int offset, int count, Sink sink) {
        for (int i = offset; i < offset + count; i++) {
            byte b = bytes[i];
            if (b == '\n') {
                endLine(sink);
            } else if (discarding) {
                discarded++;
            } else if (length == buffer.length) {
                discarding = true;
                discarded = length + 1L;
                length = 0;
            } else {
                buffer[length++] = b;
            }
        }
    }

    /**
     * Reads {@code in} to its end (read returns -1), feeding every chunk: the read loop of every
     * line-based reader on a blocking stream. I/O errors pass to the caller.
     */
    public void feedAll(InputStream in, Sink sink) throws IOException {
        byte[] chunk = new byte[256];
        int n;
        while ((n = in.read(chunk)) >= 0) {
            feed(chunk, 0, n, sink);
        }
    }

    /** Bytes held of a line not yet terminated; a caller may use it to detect a stalled peer. */
    public int pendingBytes() {
        return length;
    }

    /** Forgets a partial line, e.g. after the peer reset or a reply timed out. */
    public void reset() {
        length = 0;
        discarding = false;
        discarded = 0;
    }

    private void endLine(Sink sink) {
        if (discarding) {
            long dropped = discarded;
            reset();
            sink.onOverflow(dropped);
            return;
        }
        int end = length;
        if (end > 0 && buffer[end - 1] == '\r') {
            end--;
        }
        if (end > maxLineBytes) {
            // The buffer keeps one byte for a CR; a full buffer without one is a byte too long.
            length = 0;
            sink.onOverflow(end);
            return;
        }
        String line = new String(buffer, 0, end, StandardCharsets.ISO_8859_1);
        length = 0;
        sink.onLine(line);
    }
}
