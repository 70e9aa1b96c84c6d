// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.OptionalLong;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.DeviceConnection;
import org.glovearm.client.link.server.WriteListener;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;

/**
 * Measures, per link, when a command's bytes are handed to the link's device or socket: a serial
 * link's output stream is wrapped ({@link #wrap}), a server link's connection calls a hook
 * ({@link #serverWrites}); either way a write is stamped on the injected clock just before the
 * bytes go down (so the link's own transfer time is excluded). The capture loop later asks when
 * the command of a frame was written, for the latency from "frame ready" to "bytes written".
 */
public final class LatencyRecorder {
    /** Writes remembered per link; a few seconds at 30 fps is far more than a lookup needs. */
    private static final int KEPT_WRITES = 256;

    private record Write(ArmCommand command, long atNs) {
    }

    private final Clock clock;
    private final Map<String, Deque<Write>> writes = new LinkedHashMap<>();

    public LatencyRecorder(Clock clock) {
        this.clock = clock;
    }

    /** The names of the links wrapped so far, in the order they were wrapped. */
    public synchronized Iterable<String> links() {
        return java.util.List.copyOf(writes.keySet());
    }

    /** Wraps a serial device opener so its connections' writes are stamped as link {@code link}. */
    public DeviceConnection.Opener wrap(String link, DeviceConnection.Opener inner) {
        register(link);
        return new DeviceConnection.Opener() {
            @Override
            public DeviceConnection open() throws IOException {
                DeviceConnection c = inner.open();
                OutputStream out = stamped(link, c.output());
                return new DeviceConnection() {
                    @Override
                    public InputStream input() {
                        return c.input();
                    }

                    @Override
                    public OutputStream output() {
                        return out;
                    }

                    @Override
                    public void close() throws IOException {
                        c.close();
                    }
                };
            }

            @Override
            public String describe() {
                return inner.describe();
            }
        };
    }

    /**
     * The hook a server connection calls around handing a line to the kernel, stamping its
     * command as link {@code link} (plain TCP and TLS alike): see {@link WriteListener}.
     */
    public WriteListener serverWrites(String link) {
        register(link);
        return new WriteListener() {
            @Override
            public long nowNs() {
                return clock.nowNs();
            }

            @Override
            public void written(byte[] line, int offset, int length, long atNs) {
                LatencyRecorder.this.written(link, line, offset, length, atNs);
            }
        };
    }

    private synchronized void register(String link) {
        writes.putIfAbsent(link, new ArrayDeque<>());
    }

    OutputStream stamped(String link, OutputStream inner) {
        return new FilterOutputStream(inner) {
            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                // Stamped when handed over (the link's transfer time is not the client's), and
                // recorded only once the write succeeded: a refused write was never sent.
                long atNs = clock.nowNs();
                out.write(b, off, len);
                written(link, b, off, len, atNs);
            }

            @Override
            public void write(int b) throws IOException {
                out.write(b);
            }
        };
    }

    /** Records the command in a line of bytes written at {@code atNs}; other lines are ignored. */
    void written(String link, byte[] b, int off, int len, long atNs) {
        int end = off + len;
        while (end > off && (b[end - 1] == '\n' || b[end - 1] == '\r')) {
            end--;
        }
        if (end - off == 0 || end - off > ArmCommandCodec.MAX_COMMAND_CHARS || b[off] != '(') {
            return;
        }
        ArmCommand command;
        try {
            command = ArmCommandCodec.parse(new String(b, off, end - off, StandardCharsets.US_ASCII));
        } catch (ProtocolException e) {
            return;
        }
        synchronized (this) {
            Deque<Write> d = writes.computeIfAbsent(link, k -> new ArrayDeque<>());
            d.addLast(new Write(command, atNs));
            if (d.size() > KEPT_WRITES) {
                d.removeFirst();
            }
        }
    }

    /**
     * Nanoseconds from {@code readyNs} to the first write of {@code command} on {@code link} at or
     * after it; empty when it has not been written (yet, or ever: superseded or the link was down).
     */
    public synchronized OptionalLong latencyNs(String link, ArmCommand command, long readyNs) {
        Deque<Write> d = writes.get(link);
        if (d != null) {
            for (Write w : d) {
                if (w.atNs() >= readyNs && w.command().equals(command)) {
                    return OptionalLong.of(w.atNs() - readyNs);
                }
            }
        }
        return OptionalLong.empty();
    }

    /** The p-th percentile (0..100) of {@code samplesNs}, nearest-rank; NaN when there are none. */
    public static double percentile(long[] samplesNs, double p) {
        if (samplesNs.length == 0) {
            return Double.NaN;
        }
        long[] sorted = samplesNs.clone();
        Arrays.sort(sorted);
        int rank = (int) Math.ceil(p / 100 * sorted.length);
        return sorted[Math.max(0, Math.min(sorted.length - 1, rank - 1))];
    }
}
