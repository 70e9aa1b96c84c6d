package org.glovearm.client.link;

import java.io.IOException;
import java.io.InputStream;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.LineFramer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The link to the arm's board over a serial line (docs/protocol.md, "Serial line").
 *
 * <p>One command is in flight at a time: the link writes a line, then waits for its {@code ok} or
 * {@code error:N} before the next, so the board's small receive buffer never overflows. Commands
 * submitted meanwhile replace each other (latest value wins). A reply that does not come within
 * the reply timeout is counted and the link moves on; a lost device is closed and opened again
 * with a growing back-off. None of this ever blocks {@link #submit}.
 *
 * <p>Threads: {@code arm-link-io} writes and waits for replies, {@code arm-link-reader} reads the
 * device and cuts replies into lines.
 */
public final class SerialArmLink implements ArmLink {
    private static final Logger log = LoggerFactory.getLogger(SerialArmLink.class);
    /** Longest reply or banner line accepted from the board. */
    static final int MAX_REPLY_BYTES = 128;

    /** Timing of the link; all in milliseconds. */
    public record Timing(long replyTimeoutMs, long minBackoffMs, long maxBackoffMs) {
        /** At 9600 bps a 14-byte line and its reply take about 20 ms; 500 ms is a generous wait. */
        public static final Timing DEFAULT = new Timing(500, 100, 2_000);
    }

    private final DeviceConnection.Opener opener;
    private final Timing timing;
    private final LatestValue<ArmCommand> pending = new LatestValue<>();
    private final BlockingQueue<String> replies = new LinkedBlockingQueue<>();
    private final Thread ioThread;
    private volatile boolean closed;
    private volatile DeviceConnection connection;
    private volatile boolean awaitingReply;

    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong acknowledged = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong superseded = new AtomicLong();
    private final AtomicLong timeouts = new AtomicLong();
    private final AtomicLong reconnects = new AtomicLong();

    public SerialArmLink(DeviceConnection.Opener opener, Timing timing) {
        this.opener = opener;
        this.timing = timing;
        this.ioThread = new Thread(this::runIo, "arm-link-io");
        ioThread.setDaemon(true);
        ioThread.start();
    }

    /** Opens the serial device at {@code path} (e.g. /dev/ttyACM0 or a pty) at {@code baud}, 8N1. */
    public static SerialArmLink open(String path, int baud) {
        return new SerialArmLink(new SerialPortOpener(path, baud), Timing.DEFAULT);
    }

    @Override
    public void submit(ArmCommand command) {
        submitted.incrementAndGet();
        if (pending.put(command)) {
            superseded.incrementAndGet();
        }
    }

    @Override
    public boolean isIdle() {
        return pending.isEmpty() && !awaitingReply;
    }

    @Override
    public LinkStats stats() {
        return new LinkStats(submitted.get(), sent.get(), acknowledged.get(), rejected.get(),
                superseded.get(), timeouts.get(), reconnects.get());
    }

    @Override
    public void close() {
        closed = true;
        ioThread.interrupt();
        closeConnection();
        try {
            ioThread.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void runIo() {
        long backoffMs = timing.minBackoffMs();
        boolean everConnected = false;
        while (!closed) {
            try {
                connect();
                if (everConnected) {
                    reconnects.incrementAndGet();
                }
                everConnected = true;
                backoffMs = timing.minBackoffMs();
                serve();
            } catch (IOException e) {
                log.warn("arm link {}: {}; retrying in {} ms", opener.describe(), e.getMessage(), backoffMs);
            } catch (InterruptedException e) {
                break;
            }
            closeConnection();
            if (!sleepQuietly(backoffMs)) {
                break;
            }
            backoffMs = Math.min(timing.maxBackoffMs(), backoffMs * 2);
        }
        closeConnection();
    }

    private void connect() throws IOException {
        DeviceConnection c = opener.open();
        replies.clear();
        connection = c;
        Thread reader = new Thread(() -> readReplies(c), "arm-link-reader");
        reader.setDaemon(true);
        reader.start();
        log.info("arm link open on {}", opener.describe());
    }

    /** Sends commands one at a time until the connection fails. */
    private void serve() throws IOException, InterruptedException {
        while (!closed) {
            ArmCommand command = pending.take(timing.replyTimeoutMs());
            DeviceConnection c = connection;
            if (c == null) {
                throw new IOException("device closed");
            }
            if (command == null) {
                continue;
            }
            awaitingReply = true;
            try {
                c.output().write(ArmCommandCodec.encodeLine(command));
                c.output().flush();
                sent.incrementAndGet();
                awaitReply(command);
            } finally {
                awaitingReply = false;
            }
        }
    }

    private void awaitReply(ArmCommand command) throws IOException, InterruptedException {
        long deadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timing.replyTimeoutMs());
        while (true) {
            String line = replies.poll(Math.max(0, deadlineNs - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (line == null) {
                timeouts.incrementAndGet();
                log.warn("arm link: no reply to {} within {} ms", command, timing.replyTimeoutMs());
                return;
            }
            if (line.equals(LOST)) {
                throw new IOException("device vanished");
            }
            if (line.equals("ok")) {
                acknowledged.incrementAndGet();
                return;
            }
            if (line.startsWith("error:")) {
                rejected.incrementAndGet();
                log.warn("arm rejected {}: {}", command, line);
                return;
            }
            log.info("arm says: {}", line);
        }
    }

    /** Marker the reader queues when the device is gone; no device line can contain a NUL. */
    private static final String LOST = "\u0000lost";

    private void readReplies(DeviceConnection c) {
        LineFramer framer = new LineFramer(MAX_REPLY_BYTES);
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                replies.add(line);
            }

            @Override
            public void onOverflow(long droppedBytes) {
                log.warn("arm link: dropped a {}-byte line from the device", droppedBytes);
            }
        };
        byte[] buffer = new byte[256];
        try {
            InputStream in = c.input();
            int n;
            while ((n = in.read(buffer)) >= 0) {
                framer.feed(buffer, 0, n, sink);
            }
        } catch (IOException e) {
            if (!closed) {
                log.warn("arm link read failed: {}", e.getMessage());
            }
        }
        replies.add(LOST);
    }

    private void closeConnection() {
        DeviceConnection c = connection;
        connection = null;
        if (c != null) {
            try {
                c.close();
            } catch (IOException e) {
                log.debug("closing arm device", e);
            }
        }
    }

    private boolean sleepQuietly(long ms) {
        try {
            Thread.sleep(ms);
            return !closed;
        } catch (InterruptedException e) {
            return false;
        }
    }
}
