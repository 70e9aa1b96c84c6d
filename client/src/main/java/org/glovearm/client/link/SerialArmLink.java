// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.base.ReconnectLoop;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.BoardReply;
import org.glovearm.protocol.LineFramer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The link to the arm's board over a serial line (docs/protocol.md, "Serial line"): the threads and
 * the device around the pure {@link SerialStreamer}, which holds the character-counting window,
 * the FIFO of lines in flight, the latest-value slot, stop and resume, and the resynchronisation
 * ({@link Resync}). This class only moves bytes and time to it and logs what it reports.
 *
 * <p><b>Who writes.</b> {@link #submit} writes the line itself, on the caller's thread, when the
 * window has room: the bytes are with the device driver before {@code submit} returns, with no
 * thread wake-up in between. Otherwise the command waits in the streamer's slot and the
 * {@code arm-link-io} thread writes it when a reply frees room. The caller's write cannot block:
 * the device holds at most the bytes in flight (the window, at most 100, which the board has not
 * answered yet) plus a few real-time bytes, far below the kernel's output buffer for a tty or a
 * USB-serial adapter (4 KB), and {@link SerialPortOpener} writes without waiting for the bytes to
 * leave the wire and fails a write fast when its output queue has stalled.
 *
 * <p>{@link #stop} writes the firmware's real-time stop byte {@code !} at once, from the caller's
 * thread: the board acts on it in its receive interrupt, even in the middle of a line, so it does
 * not wait for the lines in flight or their replies (a line the board completes after it is
 * answered {@code error:6}, which still answers the FIFO's head). On the wire it follows the bytes
 * already queued for it: at most the two lines in flight, 30 ms at 9600 bps. {@link #resume}
 * writes {@code ~}.
 *
 * <p>A lost device is closed and opened again by the shared {@link ReconnectLoop}, with a growing
 * back-off; one log line per outage and reason. The board counts as back once it speaks on a new
 * connection, not when its port opens: a board that opens and never answers (hung, or other
 * firmware) would otherwise be "back" and "gone" again on every attempt.
 *
 * <p>Threads: the caller's thread writes its line when the window has room, and stop/resume bytes;
 * {@code arm-link-io} hands the board's lines and the passing time to the streamer, writes what it
 * returns and reconnects; {@code arm-link-reader} reads the device and cuts replies into lines.
 * Every call into the streamer and every write to the device happens under one lock, so bytes of
 * different writers never mix. Time is the injected {@link Clock}'s.
 */
public final class SerialArmLink implements ArmLink {
    private static final Logger log = LoggerFactory.getLogger(SerialArmLink.class);
    /** Longest reply or banner line accepted from the board. */
    static final int MAX_REPLY_BYTES = 128;
    /** Unanswered status queries in a row after which the board counts as gone. */
    static final int MAX_FAILED_RESYNCS = Resync.MAX_QUERIES;
    static final int MAX_LINES_IN_FLIGHT = SerialStreamer.MAX_LINES_IN_FLIGHT;
    static final int WINDOW_BYTES = SerialStreamer.WINDOW_BYTES;
    /**
     * Marker the reader queues when the device is gone, compared by identity: a device may send
     * any bytes, this very line included, but never this object.
     */
    private static final String LOST = new String("device lost");

    /**
     * Timing of the link; all in milliseconds. {@code replyTimeoutMs} is how long the FIFO's head
     * may wait for its reply once it is the head; {@code resyncTimeoutMs} is how long one status
     * query may take to be answered: at 9600 bps a status report alone takes 30 ms, behind
     * pending replies or a listing longer.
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
    private final Clock clock;
    private final Runnable threadSetup;
    private final SerialCounters counters = new SerialCounters();
    private final ReconnectLoop loop;
    private final Thread ioThread;
    private volatile boolean closed;

    /** Guards the streamer, the session and every write to the device. */
    private final Object lock = new Object();
    private final SerialStreamer streamer;
    private Session session;
    /** The board sent a protocol line on the current connection; io thread only. */
    private boolean heardThisSession;

    public SerialArmLink(DeviceConnection.Opener opener, Timing timing) {
        this(opener, timing, () -> { });
    }

    /**
     * As {@link #SerialArmLink(DeviceConnection.Opener, Timing)}, with {@code threadSetup} run
     * first on each of the link's own threads (the io thread, and each connection's reader): the
     * client raises their priority with it, as it does the capture thread's, since the reader's
     * {@code ok} is what frees the window for the capture thread's next line.
     */
    public SerialArmLink(DeviceConnection.Opener opener, Timing timing, Runnable threadSetup) {
        this(opener, timing, threadSetup, Clock.SYSTEM);
    }

    /** As above, on {@code clock}: its time stamps every event and its sleeps are the back-off. */
    public SerialArmLink(DeviceConnection.Opener opener, Timing timing, Runnable threadSetup, Clock clock) {
        this.opener = opener;
        this.timing = timing;
        this.clock = clock;
        this.threadSetup = threadSetup;
        this.streamer = new SerialStreamer(TimeUnit.MILLISECONDS.toNanos(timing.replyTimeoutMs()),
                TimeUnit.MILLISECONDS.toNanos(timing.resyncTimeoutMs()), counters, new LoggedEvents());
        this.loop = new ReconnectLoop(clock, new Backoff(timing.minBackoffMs(), timing.maxBackoffMs()),
                new ReconnectLoop.Log() {
                    @Override
                    public void down(String why, long delayMs, long maxDelayMs) {
                        log.warn("arm link {}: {}; retrying in {} ms, then at most {} ms apart, until it is back",
                                opener.describe(), why, delayMs, maxDelayMs);
                    }

                    @Override
                    public void retrying(String why, long delayMs) {
                        log.debug("arm link {}: {}; retrying in {} ms", opener.describe(), why, delayMs);
                    }
                });
        this.ioThread = new Thread(this::runIo, "arm-link-io");
        ioThread.setDaemon(true);
        ioThread.start();
    }

    /** Opens the serial device at {@code path} (e.g. /dev/ttyACM0 or a pty) at {@code baud}, 8N1. */
    public static SerialArmLink open(String path, int baud) {
        return new SerialArmLink(new SerialPortOpener(path, baud), Timing.DEFAULT);
    }

    /** Writes the command now when the window has room, else leaves it waiting; never blocks on the board. */
    @Override
    public void submit(ArmCommand command) {
        synchronized (lock) {
            write(streamer.submit(command, clock.nowNs()));
        }
    }

    @Override
    public void stop() {
        synchronized (lock) {
            write(streamer.stop());
        }
        log.info("arm link: stop sent");
    }

    @Override
    public void resume() {
        synchronized (lock) {
            write(streamer.resume());
        }
        log.info("arm link: resume sent");
    }

    public boolean isStopped() {
        synchronized (lock) {
            return streamer.isStopped();
        }
    }

    /** True while a device is open and no write to it has failed. */
    public boolean isConnected() {
        synchronized (lock) {
            return session != null && streamer.isConnected();
        }
    }

    /** Commands dropped because the link was stopped when they were submitted or waiting. */
    public long droppedWhileStopped() {
        return counters.droppedWhileStopped.get();
    }

    /**
     * Replies that came with no line in flight, dropped: after a board reset, the reply to a line
     * the reset board still received, or a board that talks out of turn.
     */
    public long strayReplies() {
        return counters.strayReplies.get();
    }

    @Override
    public boolean isIdle() {
        synchronized (lock) {
            return streamer.isIdle();
        }
    }

    /** Whether the link's own thread has ended (for tests: after {@link #close}, it must have). */
    boolean ioThreadEnded() {
        return !ioThread.isAlive();
    }

    /** The commands written and not yet answered, oldest first (for tests). */
    List<ArmCommand> linesInFlight() {
        synchronized (lock) {
            return streamer.linesInFlight();
        }
    }

    @Override
    public LinkStats stats() {
        return counters.stats();
    }

    /** Banners seen: how often the board reset (power, watchdog, DTR on open) while linked. */
    public long boardResets() {
        return counters.boardResets.get();
    }

    @Override
    public void close() {
        closed = true;
        ioThread.interrupt();
        closeSession();
        try {
            ioThread.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** What a reset's cause tells the user; empty when it needs nothing done. */
    static String resetAdvice(String banner) {
        BoardReply reply = BoardReply.parse(banner);
        return reply instanceof BoardReply.Banner b ? resetAdvice(b) : "";
    }

    static String resetAdvice(BoardReply.Banner banner) {
        return switch (banner.cause()) {
            case "brownout" -> " (the board's supply dipped: never power the servos from the board's 5 V pin; give"
                    + " them their own 5-6 V supply and join the grounds, README \"Power\")";
            case "watchdog" -> " (the firmware stopped responding and its watchdog restarted it)";
            default -> "";
        };
    }

    // ---- writing: every byte leaves through write, under the lock

    /**
     * Writes what the streamer returned to the current device; a failed write tells the streamer
     * the device is gone and wakes the io thread, which handles it as a lost device. Caller holds
     * the lock.
     */
    private void write(SerialStreamer.Output out) {
        Session s = session;
        if (out.isEmpty() || s == null) {
            return;
        }
        try {
            s.device.output().write(out.bytes());
            s.device.output().flush();
            counters.sent.addAndGet(out.lines());
        } catch (IOException e) {
            log.warn("arm link: write to {} failed: {}", opener.describe(), e.getMessage());
            streamer.disconnected();
            s.lines.add(LOST);
        }
    }

    // ---- the io thread: one session of the reconnect loop per connection

    private void runIo() {
        threadSetup.run();
        boolean[] everConnected = {false};
        loop.run(connected -> {
            try {
                Session s = connect();
                if (everConnected[0]) {
                    counters.reconnects.incrementAndGet();
                }
                everConnected[0] = true;
                connected.run();
                logOpen();
                serve(s);
                return "closed";
            } catch (IOException e) {
                return e.getMessage();
            } catch (RuntimeException e) {
                // A bug here must not end the link for good: the arm would hold until a restart.
                log.error("arm link {}: the session failed", opener.describe(), e);
                return e.toString();
            } finally {
                closeSession();
            }
        }, () -> closed);
        closeSession();
    }

    private void logOpen() {
        if (loop.retry().isDown()) {
            log.debug("arm link {}: open again, waiting for the board to speak", opener.describe());
        } else {
            log.info("arm link open on {}", opener.describe());
        }
    }

    /**
     * A reply, report or banner came from the board (a line of the protocol: another device's
     * chatter does not count); the first one on a connection during an outage ends it.
     */
    private void heard() {
        if (heardThisSession) {
            return;
        }
        heardThisSession = true;
        if (loop.retry().isDown()) {
            log.info("arm link open on {} again, {} ms after it went away", opener.describe(),
                    loop.retry().recovered(loop.nowMs()));
        }
    }

    private Session connect() throws IOException {
        Session s = new Session(opener.open());
        heardThisSession = false;
        s.startReader();
        synchronized (lock) {
            session = s;
            write(streamer.connected(clock.nowNs()));
        }
        return s;
    }

    /** Hands the device's lines and the passing time to the streamer until the connection fails. */
    private void serve(Session s) throws IOException, InterruptedException {
        while (!closed) {
            long waitNs;
            synchronized (lock) {
                waitNs = Math.max(0, streamer.nextDeadlineNs(clock.nowNs()) - clock.nowNs());
            }
            String line = s.lines.poll(waitNs, TimeUnit.NANOSECONDS);
            if (line == LOST) {
                throw new IOException(closed ? "closed" : "device vanished");
            }
            synchronized (lock) {
                if (line != null) {
                    BoardReply reply = BoardReply.parse(line);
                    if (!(reply instanceof BoardReply.Other || reply instanceof BoardReply.Message)) {
                        heard();
                    }
                    write(streamer.onLine(reply, clock.nowNs()));
                } else {
                    write(streamer.onTick(clock.nowNs()));
                }
            }
        }
    }

    private void closeSession() {
        Session s;
        synchronized (lock) {
            s = session;
            session = null;
            streamer.disconnected();
        }
        if (s != null) {
            s.close();
        }
    }

    /** The streamer's reports in the log's words; called under the lock on the io or caller's thread. */
    private final class LoggedEvents implements SerialStreamer.Events {
        @Override
        public void rejected(ArmCommand command, BoardReply.Rejected reply) {
            log.warn("arm rejected {}: {}", command, reply.line());
        }

        @Override
        public void stray(BoardReply reply) {
            log.warn("arm link: reply {} with no line in flight, dropped", reply.line());
        }

        @Override
        public void timedOut(ArmCommand unanswered) {
            if (loop.retry().isDown()) { // not back since it went away: the outage's own line says why
                log.debug("arm link: no reply to {} within {} ms", unanswered, timing.replyTimeoutMs());
            } else {
                log.warn("arm link: no reply to {} within {} ms", unanswered, timing.replyTimeoutMs());
            }
        }

        @Override
        public void boardReset(BoardReply.Banner banner, boolean beforeAnyReply) {
            String advice = resetAdvice(banner);
            if (beforeAnyReply && advice.isEmpty()) {
                // Opening an Uno's port resets it (DTR): a banner before any reply is the board starting.
                log.info("arm board started: {}", banner.line());
            } else {
                log.warn("arm board reset: {}{}", banner.line(), advice);
            }
        }

        @Override
        public void resynchronised(BoardReply last) {
            log.info("arm link resynchronised: {}", last.line());
        }

        @Override
        public void dropped(BoardReply line) {
            log.debug("arm link: dropped {}", line.line());
        }

        @Override
        public void said(BoardReply line) {
            log.info("arm says: {}", line.line());
        }
    }

    /**
     * One open device and the lines its reader cut from it. Each connection has its own queue, so
     * a reader still ending on an old connection never reaches the next one.
     */
    private final class Session {
        final DeviceConnection device;
        final BlockingQueue<String> lines = new LinkedBlockingQueue<>();

        Session(DeviceConnection device) {
            this.device = device;
        }

        void startReader() {
            Thread reader = new Thread(this::read, "arm-link-reader");
            reader.setDaemon(true);
            reader.start();
        }

        void close() {
            try {
                device.close();
            } catch (IOException e) {
                log.debug("closing arm device", e);
            }
        }

        private void read() {
            threadSetup.run();
            LineFramer framer = new LineFramer(MAX_REPLY_BYTES);
            LineFramer.Sink sink = LineFramer.Sink.of(lines::add,
                    dropped -> log.warn("arm link: dropped a {}-byte line from the device", dropped));
            try {
                framer.feedAll(device.input(), sink);
            } catch (IOException e) {
                if (!closed) {
                    log.warn("arm link read failed: {}", e.getMessage());
                }
            }
            lines.add(LOST);
        }
    }
}
