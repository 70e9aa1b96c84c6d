// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A board the test speaks for, in place of a serial port: it sees each line the link writes
 * (with the thread that wrote it) and answers with any bytes the test gives. Real-time bytes
 * ({@code ?}, {@code !}, {@code ~}) are never part of a line, as on the firmware; they are
 * counted, and every byte shows in {@link #wire()} in the order written.
 */
final class ScriptedBoard implements DeviceConnection.Opener {
    /** A line the link wrote, without its LF, and the name of the thread that wrote its last byte. */
    record Written(String line, String thread) {
    }

    private final LinkedBlockingQueue<Written> linesFromHost = new LinkedBlockingQueue<>();
    private final StringBuilder wire = new StringBuilder();
    private final AtomicInteger opens = new AtomicInteger();
    private final AtomicInteger statusQueries = new AtomicInteger();
    private volatile PipedOutputStream toHost;

    @Override
    public DeviceConnection open() throws IOException {
        opens.incrementAndGet();
        PipedInputStream hostReads = new PipedInputStream(1 << 16);
        toHost = new PipedOutputStream(hostReads);
        StringBuilder line = new StringBuilder();
        OutputStream hostWrites = new OutputStream() {
            @Override
            public void write(int b) {
                synchronized (wire) {
                    wire.append((char) b);
                }
                if (b == '?') {
                    statusQueries.incrementAndGet();
                } else if (b == '!' || b == '~') {
                    return;
                } else if (b == '\n') {
                    linesFromHost.add(new Written(line.toString(), Thread.currentThread().getName()));
                    line.setLength(0);
                } else {
                    line.append((char) b);
                }
            }
        };
        return new DeviceConnection() {
            @Override
            public InputStream input() {
                return hostReads;
            }

            @Override
            public OutputStream output() {
                return hostWrites;
            }

            @Override
            public void close() throws IOException {
                hostReads.close();
            }
        };
    }

    int opens() {
        return opens.get();
    }

    int statusQueries() {
        return statusQueries.get();
    }

    /** Every byte the link wrote so far, over all connections. */
    String wire() {
        synchronized (wire) {
            return wire.toString();
        }
    }

    /** The board sends {@code bytes} (ISO-8859-1, so any byte value can be given). */
    void say(String bytes) throws IOException {
        toHost.write(bytes.getBytes(StandardCharsets.ISO_8859_1));
        toHost.flush();
    }

    /** The cable is pulled: the link reads the end of its stream. */
    void vanish() throws IOException {
        toHost.close();
    }

    /** The next line the link wrote; fails when none comes within 5 s. */
    Written nextWritten() throws InterruptedException {
        Written w = linesFromHost.poll(5, TimeUnit.SECONDS);
        if (w == null) {
            throw new AssertionError("the link sent nothing");
        }
        return w;
    }

    String nextLine() throws InterruptedException {
        return nextWritten().line();
    }

    /** The next line written within {@code ms}, or null: for checks that nothing went out. */
    String lineWithin(long ms) throws InterruptedException {
        Written w = linesFromHost.poll(ms, TimeUnit.MILLISECONDS);
        return w == null ? null : w.line();
    }
}
