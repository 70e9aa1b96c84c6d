package org.glovearm.client.link;

import org.glovearm.client.base.Outage;

import org.glovearm.client.base.Backoff;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.List;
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
 * <p><b>Streaming with character counting</b>, as GRBL's host streamer does it: the link keeps a
 * FIFO of the lines in flight (written, not yet answered) and writes the next line without
 * waiting for the previous reply. The board answers every line, {@code ok} or {@code error:N}, in
 * the order of the lines, so each reply answers the FIFO's head. One rule,
 * {@link #windowHasRoom}, decides whether a line may be written now: the link is connected, not
 * stopped and not resynchronising, fewer than {@value #MAX_LINES_IN_FLIGHT} lines are in flight,
 * and the bytes in flight plus the new line fit {@value #WINDOW_BYTES} bytes, so the board's
 * receive ring never overflows.
 *
 * <p><b>Who writes.</b> {@link #submit} writes the line itself, on the caller's thread, when the
 * window has room: the bytes are with the device driver before {@code submit} returns, with no
 * thread wake-up in between. Otherwise the command waits in a one-command slot, where a newer
 * command replaces it (latest value wins, counted as {@code superseded}), and the
 * {@code arm-link-io} thread writes it when a reply frees room. The caller's write cannot block:
 * the device holds at most the bytes in flight (the window, at most 100, which the board has not
 * answered yet) plus a few real-time bytes, far below the kernel's output buffer for a tty or a
 * USB-serial adapter (4 KB), and {@link SerialPortOpener} writes without waiting for the bytes to
 * leave the wire and fails a write fast when its output queue has stalled.
 *
 * <p><b>Recovery</b>, in the firmware's terms (docs/protocol.md, "Serial line (firmware)"):
 * <ul>
 *   <li>A head that gets no reply within the reply timeout is counted, then the link
 *       resynchronises: it closes the window, sends the status query byte {@code ?} twice and
 *       drops every line up to the second status report (see {@link #resynchronise}), forgets the
 *       whole FIFO and opens the window again, so a late reply is never taken for a later line's.
 *       A board that answers no query {@value #MAX_FAILED_RESYNCS} times running is treated as
 *       lost.</li>
 *   <li>A banner ({@code glovearm <version> reset:<cause>}) means the board reset: it lost its
 *       receive ring, so the FIFO is forgotten, and it forgot its pose (it sends no pulses until
 *       told), so the last command sent is written again, unless a newer one waits; a banner in
 *       the middle of a resynchronisation ends it at once. The same happens after every
 *       reconnect.</li>
 *   <li>A lost device is closed and opened again with a growing back-off.</li>
 * </ul>
 *
 * <p>{@link #stop} writes the firmware's real-time stop byte {@code !} at once, from the caller's
 * thread: the board acts on it in its receive interrupt, even in the middle of a line, so it does
 * not wait for the lines in flight or their replies (a line the board completes after it is
 * answered {@code error:6}, which still answers the FIFO's head). On the wire it follows the
 * bytes already queued for it: at most the two lines in flight, 30 ms at 9600 bps. The waiting command is dropped,
 * and commands submitted while stopped are dropped and counted ({@link #droppedWhileStopped}).
 * {@link #resume} writes {@code ~}. A stopped link resends no pose after a board reset or a
 * reconnect; it sends {@code !} again on every reconnect (the board may not have seen it), and
 * after a resume {@code ~} on the next one.
 *
 * <p>Threads: the caller's thread writes its line when the window has room, and stop/resume bytes;
 * {@code arm-link-io} reads replies, writes what waits when a reply frees room, watches the reply
 * timeout and reconnects; {@code arm-link-reader} reads the device and cuts replies into lines.
 * Every write to the device happens under one lock, so bytes of different writers never mix.
 */
public final class SerialArmLink implements ArmLink {
    private static final Logger log = LoggerFactory.getLogger(SerialArmLink.class);
    /** Longest reply or banner line accepted from the board. */
    static final int MAX_REPLY_BYTES = 128;
    /** Unanswered status queries in a row after which the board counts as gone. */
    static final int MAX_FAILED_RESYNCS = 3;
    /** How every firmware banner starts (firmware/report.c). */
    static final String BANNER_PREFIX = "glovearm ";
    /**
     * Lines in flight, at most. Two keep the wire busy: the next line is written while the one
     * before it is still being transferred (a 14-byte line takes 14.6 ms at 9600 bps, its
     * {@code ok} arrives 3.4 ms after the line ends), so the board never waits for the host. More
     * would only queue commands on the wire: a new line waits behind every line written before
     * it, so with two the newest command waits behind at most the one line being transferred
     * (15 ms), where the 100-byte window of GRBL-style streaming (7 lines ahead) made it wait
     * about 110 ms (docs/benchmarks.md). For an arm the freshest pose matters, not every pose.
     */
    static final int MAX_LINES_IN_FLIGHT = 2;
    /**
     * Bytes in flight, at most: the firmware's receive ring ({@code RX_BUFFER_BYTES} = 128 in
     * firmware/config.h) holds 127 bytes; 27 are kept free as margin for real-time bytes and for a
     * firmware built with a smaller ring. With {@value #MAX_LINES_IN_FLIGHT} lines of at most 14
     * bytes the line count binds first; the byte count guards any longer line.
     */
    static final int WINDOW_BYTES = 100;
    private static final byte[] STATUS_QUERY = {'?'};
    private static final byte[] STOP = {'!'};
    private static final byte[] RESUME = {'~'};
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

    /** A line written and not yet answered. */
    private record InFlight(ArmCommand command, int bytes) {
    }

    private final DeviceConnection.Opener opener;
    private final Timing timing;
    private final Thread ioThread;
    private volatile boolean closed;

    /** Guards the fields below and every write to the device. */
    private final Object lock = new Object();
    private Session session;
    private final ArrayDeque<InFlight> inFlight = new ArrayDeque<>();
    private int inFlightBytes;
    /** When the FIFO's head, if any, has waited too long for its reply. */
    private long headDeadlineNs;
    /** The latest-value slot: the newest command the window had no room for. */
    private ArmCommand waiting;
    private ArmCommand lastSent;
    private boolean resynchronising;
    private volatile boolean stopped;
    /** Set by the first stop: from then on a reconnect tells the board the link's stop state. */
    private boolean everStopped;

    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong acknowledged = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong superseded = new AtomicLong();
    private final AtomicLong timeouts = new AtomicLong();
    private final AtomicLong reconnects = new AtomicLong();
    private final AtomicLong boardResets = new AtomicLong();
    /** A reply came on the current connection; a banner before one is the reset that opening caused. */
    private volatile boolean answeredThisSession;
    /**
     * The io thread's record of the board being away, for the log. The board counts as back once it
     * speaks on a new connection, not when its port opens: a board that opens and never answers
     * (hung, or other firmware) would otherwise be "back" and "gone" again on every attempt.
     */
    private final Outage outage = new Outage();
    /** The board sent a line on the current connection; io thread only. */
    private boolean heardThisSession;
    private final AtomicLong droppedWhileStopped = new AtomicLong();
    private final AtomicLong strayReplies = new AtomicLong();
    private final Runnable threadSetup;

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
        this.opener = opener;
        this.timing = timing;
        this.threadSetup = threadSetup;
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
        submitted.incrementAndGet();
        synchronized (lock) {
            if (stopped) {
                droppedWhileStopped.incrementAndGet();
                return;
            }
            if (waiting != null) {
                superseded.incrementAndGet();
            }
            waiting = command;
            sendWaiting();
        }
    }

    @Override
    public void stop() {
        synchronized (lock) {
            stopped = true;
            everStopped = true;
            if (waiting != null) {
                waiting = null;
                droppedWhileStopped.incrementAndGet();
            }
            writeRealTime(STOP);
        }
        log.info("arm link: stop sent");
    }

    @Override
    public void resume() {
        synchronized (lock) {
            stopped = false;
            writeRealTime(RESUME);
        }
        log.info("arm link: resume sent");
    }

    public boolean isStopped() {
        return stopped;
    }

    /** True while a device is open and no write to it has failed. */
    public boolean isConnected() {
        synchronized (lock) {
            return session != null && !session.failed;
        }
    }

    /** Commands dropped because the link was stopped when they were submitted or waiting. */
    public long droppedWhileStopped() {
        return droppedWhileStopped.get();
    }

    /**
     * Replies that came with no line in flight, dropped: after a board reset, the reply to a line
     * the reset board still received, or a board that talks out of turn.
     */
    public long strayReplies() {
        return strayReplies.get();
    }

    @Override
    public boolean isIdle() {
        synchronized (lock) {
            return waiting == null && inFlight.isEmpty();
        }
    }

    /** Whether the link's own thread has ended (for tests: after {@link #close}, it must have). */
    boolean ioThreadEnded() {
        return !ioThread.isAlive();
    }

    /** The commands written and not yet answered, oldest first (for tests). */
    List<ArmCommand> linesInFlight() {
        synchronized (lock) {
            return inFlight.stream().map(InFlight::command).toList();
        }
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
        closeSession();
        try {
            ioThread.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    // ---- writing: every line leaves through sendWaiting, every byte through write; all under lock

    /** The one rule for writing a line now (character counting). Caller holds the lock. */
    private boolean windowHasRoom(int lineBytes) {
        return session != null && !session.failed && !stopped && !resynchronising
                && inFlight.size() < MAX_LINES_IN_FLIGHT
                && inFlightBytes + lineBytes <= WINDOW_BYTES;
    }

    /** Writes the waiting command when the window has room, else leaves it waiting. Caller holds the lock. */
    private void sendWaiting() {
        if (waiting == null) {
            return;
        }
        byte[] line = ArmCommandCodec.encodeLine(waiting);
        if (!windowHasRoom(line.length)) {
            return;
        }
        if (inFlight.isEmpty()) {
            restartHeadDeadline();
        }
        inFlight.add(new InFlight(waiting, line.length));
        inFlightBytes += line.length;
        lastSent = waiting; // a failed write still leaves it to be resent on the next connection
        waiting = null;
        if (write(session, line)) {
            sent.incrementAndGet();
        }
    }

    /** A real-time byte goes out now; without a device it goes out on the next connect. Caller holds the lock. */
    private void writeRealTime(byte[] b) {
        if (session != null && !session.failed) {
            write(session, b);
        }
    }

    /**
     * Writes to the session's device; a failed write marks the session failed, which the io thread
     * then handles as a lost device. Caller holds the lock.
     */
    private boolean write(Session s, byte[] bytes) {
        try {
            s.device.output().write(bytes);
            s.device.output().flush();
            return true;
        } catch (IOException e) {
            log.warn("arm link: write to {} failed: {}", opener.describe(), e.getMessage());
            s.fail();
            return false;
        }
    }

    private void restartHeadDeadline() {
        headDeadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timing.replyTimeoutMs());
    }

    /** Caller holds the lock. */
    private void forgetInFlight() {
        inFlight.clear();
        inFlightBytes = 0;
    }

    /**
     * The board may have reset while the link was away or just now: give it its pose again unless
     * a newer command waits; not while stopped, when a reset board without pulses is the safer
     * state. Caller holds the lock.
     */
    private void resendLastPose() {
        if (lastSent != null && waiting == null && !stopped) {
            waiting = lastSent;
        }
    }

    // ---- the io thread: connect, answer the FIFO's head, time out, resynchronise, reconnect

    private void runIo() {
        threadSetup.run();
        Backoff backoff = new Backoff(timing.minBackoffMs(), timing.maxBackoffMs());
        boolean everConnected = false;
        while (!closed) {
            long servedFromNs = 0;
            String failure = null;
            try {
                Session s = connect();
                if (everConnected) {
                    reconnects.incrementAndGet();
                }
                everConnected = true;
                servedFromNs = System.nanoTime();
                logOpen();
                serve(s);
            } catch (IOException e) {
                failure = e.getMessage();
            } catch (InterruptedException e) {
                break;
            } catch (RuntimeException e) {
                // A bug here must not end the link for good: the arm would hold until a restart.
                log.error("arm link {}: the session failed", opener.describe(), e);
                failure = e.toString();
            }
            closeSession();
            if (servedFromNs != 0) {
                backoff.sessionEnded(TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - servedFromNs));
            }
            long delayMs = backoff.nextDelayMs();
            if (failure != null && !closed) {
                logFailure(failure, delayMs);
            }
            if (!sleepQuietly(delayMs)) {
                break;
            }
        }
        closeSession();
    }

    /** One line per outage and reason, not per attempt (see {@link Outage}). */
    private void logFailure(String failure, long delayMs) {
        if (outage.failed(failure, TimeUnit.NANOSECONDS.toMillis(System.nanoTime()))) {
            log.warn("arm link {}: {}; retrying in {} ms, then at most {} ms apart, until it is back",
                    opener.describe(), failure, delayMs, timing.maxBackoffMs());
        } else {
            log.debug("arm link {}: {}; retrying in {} ms", opener.describe(), failure, delayMs);
        }
    }

    private void logOpen() {
        if (outage.isDown()) {
            log.debug("arm link {}: open again, waiting for the board to speak", opener.describe());
        } else {
            log.info("arm link open on {}", opener.describe());
        }
    }

    /**
     * A reply, report or banner came from the board (a line of the protocol: another device's chatter
     * does not count); the first one on a connection during an outage ends it.
     */
    private void heard() {
        if (heardThisSession) {
            return;
        }
        heardThisSession = true;
        if (outage.isDown()) {
            log.info("arm link open on {} again, {} ms after it went away", opener.describe(),
                    outage.recovered(TimeUnit.NANOSECONDS.toMillis(System.nanoTime())));
        }
    }

    private Session connect() throws IOException {
        Session s = new Session(opener.open());
        heardThisSession = false;
        s.startReader();
        synchronized (lock) {
            session = s;
            answeredThisSession = false;
            forgetInFlight(); // whatever was in flight went to the previous connection
            resynchronising = false;
            if (everStopped) {
                write(s, stopped ? STOP : RESUME);
            }
            resendLastPose();
            sendWaiting();
        }
        return s;
    }

    /** Handles the device's lines and the head's reply timeout until the connection fails. */
    private void serve(Session s) throws IOException, InterruptedException {
        while (!closed) {
            String line = s.lines.poll(nanosUntilHeadDeadline(), TimeUnit.NANOSECONDS);
            if (line != null) {
                onLine(line);
            } else if (headOverdue()) {
                recoverFromTimeout(s);
            }
        }
    }

    private long nanosUntilHeadDeadline() {
        synchronized (lock) {
            return inFlight.isEmpty() ? TimeUnit.MILLISECONDS.toNanos(timing.replyTimeoutMs())
                    : Math.max(0, headDeadlineNs - System.nanoTime());
        }
    }

    private boolean headOverdue() {
        synchronized (lock) {
            return !inFlight.isEmpty() && System.nanoTime() - headDeadlineNs >= 0;
        }
    }

    private void onLine(String line) throws IOException {
        if (line == LOST) {
            throw new IOException("device vanished");
        }
        if (line.equals("ok") || line.startsWith("error:")) {
            heard();
            answerHead(line);
        } else if (line.startsWith(BANNER_PREFIX)) {
            heard();
            onBoardReset(line);
        } else {
            log.info("arm says: {}", line);
        }
    }

    /** Replies come in the order of the lines: each answers the oldest line in flight, whose room it frees. */
    private void answerHead(String reply) {
        InFlight head;
        synchronized (lock) {
            head = inFlight.poll();
            if (head != null) {
                answeredThisSession = true;
                inFlightBytes -= head.bytes();
                restartHeadDeadline();
                sendWaiting();
            }
        }
        if (head == null) {
            strayReplies.incrementAndGet();
            log.warn("arm link: reply {} with no line in flight, dropped", reply);
        } else if (reply.equals("ok")) {
            acknowledged.incrementAndGet();
        } else {
            rejected.incrementAndGet();
            log.warn("arm rejected {}: {}", head.command(), reply);
        }
    }

    private void onBoardReset(String banner) {
        boardResets.incrementAndGet();
        String advice = resetAdvice(banner);
        if (!answeredThisSession && advice.isEmpty()) {
            // Opening an Uno's port resets it (DTR): a banner before any reply is the board starting.
            log.info("arm board started: {}", banner);
        } else {
            log.warn("arm board reset: {}{}", banner, advice);
        }
        synchronized (lock) {
            forgetInFlight(); // the reset emptied the board's receive ring: no reply will come
            resendLastPose();
            sendWaiting();
        }
    }

    /** What a reset's cause tells the user; empty when it needs nothing done. */
    static String resetAdvice(String banner) {
        if (banner.endsWith(" reset:brownout")) {
            return " (the board's supply dipped: never power the servos from the board's 5 V pin; give them"
                    + " their own 5-6 V supply and join the grounds, README \"Power\")";
        }
        if (banner.endsWith(" reset:watchdog")) {
            return " (the firmware stopped responding and its watchdog restarted it)";
        }
        return "";
    }

    private void recoverFromTimeout(Session s) throws IOException, InterruptedException {
        timeouts.incrementAndGet();
        ArmCommand unanswered;
        synchronized (lock) {
            unanswered = inFlight.peek().command();
            resynchronising = true;
        }
        if (outage.isDown()) { // not back since it went away: the outage's own line says why
            log.debug("arm link: no reply to {} within {} ms", unanswered, timing.replyTimeoutMs());
        } else {
            log.warn("arm link: no reply to {} within {} ms", unanswered, timing.replyTimeoutMs());
        }
        resynchronise(s);
        synchronized (lock) {
            forgetInFlight();
            resynchronising = false;
            sendWaiting();
        }
    }

    /**
     * After a timeout late replies may still come. The status query {@code ?} is a real-time byte
     * the board answers at once, but it can overtake replies: the firmware reports first and then
     * answers the lines complete in its ring. Since {@code ?} is written after every line in
     * flight, those lines are all in the ring when the board sees it, and it answers them right
     * after the first report, in the same pass of its main loop. A second query, written once the
     * first report is read, is answered after all of them: every line before the second report is
     * dropped, and no reply to a line in flight can come after it.
     *
     * <p>A banner ends the resynchronisation at once: the reset emptied the board's ring, so no
     * reply to a line in flight can follow it, and the board sends no pulses until it gets its
     * pose again. Waiting on for a report to a query the reset swallowed would leave the servos
     * limp for the whole status timeout (a second by default), sagging under the arm's weight.
     */
    private void resynchronise(Session s) throws IOException, InterruptedException {
        String first = awaitStatusReport(s);
        String last = first.startsWith(BANNER_PREFIX) ? first : awaitStatusReport(s);
        log.info("arm link resynchronised: {}", last);
    }

    /**
     * Sends {@code ?} until a status report or a banner comes, dropping the lines before it, and
     * returns that line.
     */
    private String awaitStatusReport(Session s) throws IOException, InterruptedException {
        for (int attempt = 1; attempt <= MAX_FAILED_RESYNCS; attempt++) {
            synchronized (lock) {
                write(s, STATUS_QUERY);
            }
            long deadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timing.resyncTimeoutMs());
            String line;
            while ((line = s.lines.poll(Math.max(0, deadlineNs - System.nanoTime()), TimeUnit.NANOSECONDS)) != null) {
                if (line == LOST) {
                    throw new IOException("device vanished");
                }
                if (line.startsWith("<")) {
                    heard();
                    return line;
                }
                if (line.startsWith(BANNER_PREFIX)) {
                    heard();
                    onBoardReset(line); // its pose goes out as the window opens again, next
                    return line;
                }
                log.debug("arm link: dropped {}", line);
            }
        }
        throw new IOException("board answers no status query");
    }

    private void closeSession() {
        Session s;
        synchronized (lock) {
            s = session;
            session = null;
        }
        if (s != null) {
            s.close();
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

    /**
     * One open device and the lines its reader cut from it. Each connection has its own queue, so
     * a reader still ending on an old connection never reaches the next one.
     */
    private final class Session {
        final DeviceConnection device;
        final BlockingQueue<String> lines = new LinkedBlockingQueue<>();
        /** A write failed; guarded by the link's lock. */
        boolean failed;

        Session(DeviceConnection device) {
            this.device = device;
        }

        void startReader() {
            Thread reader = new Thread(this::read, "arm-link-reader");
            reader.setDaemon(true);
            reader.start();
        }

        /** The io thread takes a failed write as a lost device. Caller holds the link's lock. */
        void fail() {
            failed = true;
            lines.add(LOST);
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
