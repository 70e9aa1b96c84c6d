package org.glovearm.client.link;

import java.io.IOException;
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
 * submitted meanwhile replace each other (latest value wins). None of this ever blocks
 * {@link #submit}. Recovery, in the firmware's terms (docs/protocol.md, "Serial line (firmware)"):
 * <ul>
 *   <li>A reply that does not come within the reply timeout is counted, then the link
 *       resynchronises: it sends the status query byte {@code ?} and drops every line up to the
 *       status report, so a late reply is never taken for the next command's. A board that
 *       answers no query {@value #MAX_FAILED_RESYNCS} times running is treated as lost.</li>
 *   <li>A banner ({@code glovearm <version> reset:<cause>}) means the board reset and forgot its
 *       pose (it sends no pulses until told): the last command sent is queued again, unless a
 *       newer one waits. The same happens after every reconnect.</li>
 *   <li>A lost device is closed and opened again with a growing back-off.</li>
 * </ul>
 *
 * <p>{@link #stop} writes the firmware's real-time stop byte {@code !} at once, from the caller's
 * thread: the board acts on it in its receive interrupt, even in the middle of a line, so it does
 * not wait for the command in flight or its reply (a line the board completes after it is answered
 * {@code error:6}). The waiting command is dropped, and commands submitted while stopped are
 * dropped and counted ({@link #droppedWhileStopped}). {@link #resume} writes {@code ~}. A stopped
 * link resends no pose after a board reset or a reconnect; it sends {@code !} again on every
 * reconnect (the board may not have seen it), and after a resume {@code ~} on the next one.
 *
 * <p>Threads: {@code arm-link-io} writes and waits for replies, {@code arm-link-reader} reads the
 * device and cuts replies into lines.
 */
public final class SerialArmLink implements ArmLink {
    private static final Logger log = LoggerFactory.getLogger(SerialArmLink.class);
    /** Longest reply or banner line accepted from the board. */
    static final int MAX_REPLY_BYTES = 128;
    /** Unanswered status queries in a row after which the board counts as gone. */
    static final int MAX_FAILED_RESYNCS = 3;
    /** How every firmware banner starts (firmware/report.c). */
    static final String BANNER_PREFIX = "glovearm ";
    private static final byte[] STATUS_QUERY = {'?'};
    private static final byte[] STOP = {'!'};
    private static final byte[] RESUME = {'~'};

    /**
     * Timing of the link; all in milliseconds. {@code resyncTimeoutMs} is how long one status
     * query may take to be answered: at 9600 bps a status report alone takes 30 ms, behind a
     * pending reply or listing longer.
     */
    public record Timing(long replyTimeoutMs, long minBackoffMs, long maxBackoffMs, long resyncTimeoutMs) {
        /** At 9600 bps a 14-byte line and its reply take about 20 ms; 500 ms is a generous wait. */
        public static final Timing DEFAULT = new Timing(500, 100, 2_000, 1_000);

        /** With the default resynchronisation wait of one second. */
        public Timing(long replyTimeoutMs, long minBackoffMs, long maxBackoffMs) {
            this(replyTimeoutMs, minBackoffMs, maxBackoffMs, 1_000);
        }
    }

    private final DeviceConnection.Opener opener;
    private final Timing timing;
    private final LatestValue<ArmCommand> pending = new LatestValue<>();
    private final BlockingQueue<String> replies = new LinkedBlockingQueue<>();
    private final Thread ioThread;
    private volatile boolean closed;
    private volatile DeviceConnection connection;
    private volatile ArmCommand lastSent;
    private volatile boolean awaitingReply;
    private volatile boolean stopped;
    /** Set by the first stop: from then on a reconnect tells the board the link's stop state. */
    private volatile boolean everStopped;
    /** Writers of the device: the io thread's lines and queries, and stop/resume from any thread. */
    private final Object writeLock = new Object();

    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong acknowledged = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong superseded = new AtomicLong();
    private final AtomicLong timeouts = new AtomicLong();
    private final AtomicLong reconnects = new AtomicLong();
    private final AtomicLong boardResets = new AtomicLong();
    private final AtomicLong droppedWhileStopped = new AtomicLong();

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
        if (stopped) {
            droppedWhileStopped.incrementAndGet();
        } else if (pending.put(command)) {
            superseded.incrementAndGet();
        }
    }

    @Override
    public void stop() {
        stopped = true;
        everStopped = true;
        if (pending.clear()) {
            droppedWhileStopped.incrementAndGet();
        }
        writeRealTime(STOP);
        log.info("arm link: stop sent");
    }

    @Override
    public void resume() {
        stopped = false;
        writeRealTime(RESUME);
        log.info("arm link: resume sent");
    }

    public boolean isStopped() {
        return stopped;
    }

    /** Commands dropped because the link was stopped when they were submitted or waiting. */
    public long droppedWhileStopped() {
        return droppedWhileStopped.get();
    }

    /**
     * Writes a real-time byte now; without a device it goes out on the next connect (see
     * {@link #connect}). A failed write is left to the io thread, which notices the lost device.
     */
    private void writeRealTime(byte[] b) {
        DeviceConnection c = connection;
        if (c == null) {
            return;
        }
        try {
            write(c, b);
        } catch (IOException e) {
            log.warn("arm link: real-time byte {} not sent: {}", (char) b[0], e.getMessage());
        }
    }

    private void write(DeviceConnection c, byte[] bytes) throws IOException {
        synchronized (writeLock) {
            c.output().write(bytes);
            c.output().flush();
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

    /** Banners seen: how often the board reset (power, watchdog, DTR on open) while linked. */
    public long boardResets() {
        return boardResets.get();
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
        if (everStopped) {
            write(c, stopped ? STOP : RESUME);
        }
        resendLastState();
    }

    /**
     * The board may have reset while the link was away or just now: give it its pose again; not
     * while stopped, when a reset board without pulses is the safer state.
     */
    private void resendLastState() {
        ArmCommand last = lastSent;
        if (last != null && !stopped) {
            pending.putIfEmpty(last);
        }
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
            if (stopped) { // it slipped in while stop() ran: dropped with the rest
                droppedWhileStopped.incrementAndGet();
                continue;
            }
            awaitingReply = true;
            try {
                dropStaleLines();
                lastSent = command; // before the write: a banner read meanwhile must find it to resend
                write(c, ArmCommandCodec.encodeLine(command));
                sent.incrementAndGet();
                if (!awaitReply(command)) {
                    resynchronise(c);
                }
            } finally {
                awaitingReply = false;
            }
        }
    }

    /** With one command in flight, whatever arrived before it is sent is no reply to it. */
    private void dropStaleLines() throws IOException {
        for (String line; (line = replies.poll()) != null; ) {
            if (line.equals(LOST)) {
                throw new IOException("device vanished");
            }
            log.debug("arm link: dropped {}", line);
        }
    }

    /** Waits for the reply; false when none came in time. */
    private boolean awaitReply(ArmCommand command) throws IOException, InterruptedException {
        long deadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timing.replyTimeoutMs());
        while (true) {
            String line = replies.poll(Math.max(0, deadlineNs - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (line == null) {
                timeouts.incrementAndGet();
                log.warn("arm link: no reply to {} within {} ms", command, timing.replyTimeoutMs());
                return false;
            }
            if (line.equals(LOST)) {
                throw new IOException("device vanished");
            }
            if (line.equals("ok")) {
                acknowledged.incrementAndGet();
                return true;
            }
            if (line.startsWith("error:")) {
                rejected.incrementAndGet();
                log.warn("arm rejected {}: {}", command, line);
                return true;
            }
            if (line.startsWith(BANNER_PREFIX)) {
                return true; // the reset lost the command; the reader queued it again
            }
            log.info("arm says: {}", line);
        }
    }

    /**
     * After a timeout a late reply may still come: ask for a status report, which the board sends
     * at once (a real-time byte, never queued behind lines), and drop everything before it.
     */
    private void resynchronise(DeviceConnection c) throws IOException, InterruptedException {
        for (int attempt = 1; attempt <= MAX_FAILED_RESYNCS; attempt++) {
            write(c, STATUS_QUERY);
            long deadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timing.resyncTimeoutMs());
            String line;
            while ((line = replies.poll(Math.max(0, deadlineNs - System.nanoTime()), TimeUnit.NANOSECONDS)) != null) {
                if (line.equals(LOST)) {
                    throw new IOException("device vanished");
                }
                if (line.startsWith("<")) {
                    log.info("arm link resynchronised: {}", line);
                    return;
                }
            }
        }
        throw new IOException("board answers no status query");
    }

    /** Marker the reader queues when the device is gone; no device line can contain a NUL. */
    private static final String LOST = "\u0000lost";

    private void readReplies(DeviceConnection c) {
        LineFramer framer = new LineFramer(MAX_REPLY_BYTES);
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                // The banner is queued before the resend, so the resent command can never be
                // taken as lost to this same reset.
                replies.add(line);
                if (line.startsWith(BANNER_PREFIX)) {
                    boardResets.incrementAndGet();
                    log.warn("arm board reset: {}", line);
                    resendLastState();
                }
            }

            @Override
            public void onOverflow(long droppedBytes) {
                log.warn("arm link: dropped a {}-byte line from the device", droppedBytes);
            }
        };
        try {
            framer.feedAll(c.input(), sink);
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
