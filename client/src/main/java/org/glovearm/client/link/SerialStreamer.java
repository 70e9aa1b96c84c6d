// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.BoardReply;

/**
 * The serial link's logic, pure: no thread, no device, no clock. Every event comes in with the
 * time it happened ({@code nowNs}, monotonic) and every call returns the bytes to write to the
 * board now ({@link Output}); the caller ({@link SerialArmLink}) serialises the calls and does
 * the writing.
 *
 * <p><b>Character counting</b>, as GRBL's host streamer does it: a FIFO of the lines in flight
 * (written, not yet answered); the next line is written without waiting for the previous reply.
 * The board answers every line, {@code ok} or {@code error:N}, in the order of the lines, so each
 * reply answers the FIFO's head. One rule, {@link #windowHasRoom}, decides whether a line may be
 * written now: connected, not stopped and not resynchronising, fewer than
 * {@value #MAX_LINES_IN_FLIGHT} lines in flight, and the bytes in flight plus the new line fit
 * {@value #WINDOW_BYTES} bytes, so the board's receive ring never overflows. A command the window
 * has no room for waits in a one-command slot, where a newer one replaces it (latest value wins,
 * counted as superseded).
 *
 * <p><b>Recovery</b> (docs/protocol.md, "Serial line (firmware)"): a head unanswered within the
 * reply timeout is counted and the link resynchronises ({@link Resync}), then forgets the FIFO and
 * opens the window again, so a late reply is never taken for a later line's. A banner means the
 * board reset: it lost its ring, so the FIFO is forgotten, and its pose, so the last command sent
 * goes out again unless a newer one waits. The same after every (re)connection.
 *
 * <p><b>Stop</b>: {@code !} goes out at once, ahead of the lines in flight (the board acts on it
 * in its receive interrupt); the waiting command and every command until {@code ~} are dropped
 * and counted. A stopped link resends no pose; it sends {@code !} again on every connection (the
 * board may not have seen it), and after a resume {@code ~} on the next one.
 */
final class SerialStreamer {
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
    static final byte[] STOP = {'!'};
    static final byte[] RESUME = {'~'};

    /** What the streamer did that a person may want to read; the link logs it. No-ops by default. */
    interface Events {
        /** The board refused {@code command}. */
        default void rejected(ArmCommand command, BoardReply.Rejected reply) {
        }

        /** A reply came with no line in flight (dropped). */
        default void stray(BoardReply reply) {
        }

        /** The head got no reply in time; a resynchronisation starts. */
        default void timedOut(ArmCommand unanswered) {
        }

        /** A banner: the board reset; {@code beforeAnyReply} when no reply came on this connection yet. */
        default void boardReset(BoardReply.Banner banner, boolean beforeAnyReply) {
        }

        /** A resynchronisation ended with {@code last}, the second report or a banner. */
        default void resynchronised(BoardReply last) {
        }

        /** A line dropped while resynchronising. */
        default void dropped(BoardReply line) {
        }

        /** A line outside the reply protocol (a notice, chatter). */
        default void said(BoardReply line) {
        }
    }

    /** Bytes to write now, and how many command lines are among them (counted as sent once written). */
    record Output(byte[] bytes, int lines) {
        static final Output NONE = new Output(new byte[0], 0);

        boolean isEmpty() {
            return bytes.length == 0;
        }

        Output plus(byte[] more, int moreLines) {
            if (more.length == 0) {
                return this;
            }
            if (bytes.length == 0) {
                return new Output(more, lines + moreLines);
            }
            byte[] joined = Arrays.copyOf(bytes, bytes.length + more.length);
            System.arraycopy(more, 0, joined, bytes.length, more.length);
            return new Output(joined, lines + moreLines);
        }
    }

    /** A line written and not yet answered. */
    private record InFlight(ArmCommand command, int bytes) {
    }

    private final long replyTimeoutNs;
    private final long resyncTimeoutNs;
    private final SerialCounters counters;
    private final Events events;
    private final ArrayDeque<InFlight> inFlight = new ArrayDeque<>();
    private int inFlightBytes;
    /** When the FIFO's head, if any, has waited too long for its reply. */
    private long headDeadlineNs;
    /** The latest-value slot: the newest command the window had no room for. */
    private ArmCommand waiting;
    private ArmCommand lastSent;
    private boolean connected;
    private boolean stopped;
    /** Set by the first stop: from then on a connection tells the board the link's stop state. */
    private boolean everStopped;
    /** A reply came on this connection; a banner before one is the reset that opening caused. */
    private boolean answeredThisConnection;
    /** Non-null while resynchronising. */
    private Resync resync;

    SerialStreamer(long replyTimeoutNs, long resyncTimeoutNs, SerialCounters counters, Events events) {
        this.replyTimeoutNs = replyTimeoutNs;
        this.resyncTimeoutNs = resyncTimeoutNs;
        this.counters = counters;
        this.events = events;
    }

    /** A command from the capture loop: written now when the window has room, else left waiting. */
    Output submit(ArmCommand command, long nowNs) {
        counters.submitted.incrementAndGet();
        if (stopped) {
            counters.droppedWhileStopped.incrementAndGet();
            return Output.NONE;
        }
        if (waiting != null) {
            counters.superseded.incrementAndGet();
        }
        waiting = command;
        return sendWaiting(Output.NONE, nowNs);
    }

    /** Halts the arm: {@code !} now when connected, else on the next connection. */
    Output stop() {
        stopped = true;
        everStopped = true;
        if (waiting != null) {
            waiting = null;
            counters.droppedWhileStopped.incrementAndGet();
        }
        return connected ? new Output(STOP, 0) : Output.NONE;
    }

    Output resume() {
        stopped = false;
        return connected ? new Output(RESUME, 0) : Output.NONE;
    }

    /**
     * A device was opened: whatever was in flight went to the previous connection, and the board
     * may have reset while the link was away. Its stop state first, then its pose.
     */
    Output connected(long nowNs) {
        connected = true;
        answeredThisConnection = false;
        forgetInFlight();
        resync = null;
        Output out = everStopped ? new Output(stopped ? STOP : RESUME, 0) : Output.NONE;
        resendLastPose();
        return sendWaiting(out, nowNs);
    }

    /**
     * The device failed or was closed: nothing more is written until {@link #connected}. The
     * lines in flight stay counted (the link is not idle) until then: no reply will come for them.
     */
    void disconnected() {
        connected = false;
    }

    /** A line from the board. */
    Output onLine(BoardReply line, long nowNs) {
        if (resync != null) {
            return resyncLine(line, nowNs);
        }
        if (line.answersALine()) {
            return answerHead(line, nowNs);
        }
        if (line instanceof BoardReply.Banner banner) {
            return sendWaiting(boardReset(banner), nowNs);
        }
        events.said(line);
        return Output.NONE;
    }

    /**
     * Time passes (the issue's {@code onTimeout}): a head overdue for its reply starts a
     * resynchronisation; a status query overdue is sent again.
     *
     * @throws Resync.Silent when the board answered none of the resynchronisation's queries
     */
    Output onTick(long nowNs) throws Resync.Silent {
        if (resync != null) {
            return new Output(resync.onTick(nowNs), 0);
        }
        if (inFlight.isEmpty() || nowNs - headDeadlineNs < 0) {
            return Output.NONE;
        }
        counters.timeouts.incrementAndGet();
        events.timedOut(inFlight.peek().command());
        resync = new Resync(resyncTimeoutNs);
        return new Output(resync.query(nowNs), 0);
    }

    /** When {@link #onTick} has something to do next; {@code nowNs + replyTimeout} when nothing waits. */
    long nextDeadlineNs(long nowNs) {
        if (resync != null) {
            return resync.deadlineNs();
        }
        return inFlight.isEmpty() ? nowNs + replyTimeoutNs : headDeadlineNs;
    }

    /** True when no command waits and none awaits its reply. */
    boolean isIdle() {
        return waiting == null && inFlight.isEmpty();
    }

    boolean isConnected() {
        return connected;
    }

    boolean isStopped() {
        return stopped;
    }

    boolean isResynchronising() {
        return resync != null;
    }

    /** The commands written and not yet answered, oldest first. */
    List<ArmCommand> linesInFlight() {
        return inFlight.stream().map(InFlight::command).toList();
    }

    // ---- the one rule for writing a line, and its one writer

    private boolean windowHasRoom(int lineBytes) {
        return connected && !stopped && resync == null
                && inFlight.size() < MAX_LINES_IN_FLIGHT
                && inFlightBytes + lineBytes <= WINDOW_BYTES;
    }

    /** Appends the waiting command to {@code out} when the window has room, else leaves it waiting. */
    private Output sendWaiting(Output out, long nowNs) {
        if (waiting == null) {
            return out;
        }
        byte[] line = ArmCommandCodec.encodeLine(waiting);
        if (!windowHasRoom(line.length)) {
            return out;
        }
        if (inFlight.isEmpty()) {
            headDeadlineNs = nowNs + replyTimeoutNs;
        }
        inFlight.add(new InFlight(waiting, line.length));
        inFlightBytes += line.length;
        lastSent = waiting; // a failed write still leaves it to be resent on the next connection
        waiting = null;
        return out.plus(line, 1);
    }

    /** Replies come in the order of the lines: each answers the oldest line in flight, whose room it frees. */
    private Output answerHead(BoardReply reply, long nowNs) {
        InFlight head = inFlight.poll();
        if (head == null) {
            counters.strayReplies.incrementAndGet();
            events.stray(reply);
            return Output.NONE;
        }
        answeredThisConnection = true;
        inFlightBytes -= head.bytes();
        headDeadlineNs = nowNs + replyTimeoutNs;
        if (reply instanceof BoardReply.Rejected rejected) {
            counters.rejected.incrementAndGet();
            events.rejected(head.command(), rejected);
        } else {
            counters.acknowledged.incrementAndGet();
        }
        return sendWaiting(Output.NONE, nowNs);
    }

    /** The reset emptied the board's receive ring (no reply will come) and it forgot its pose. */
    private Output boardReset(BoardReply.Banner banner) {
        counters.boardResets.incrementAndGet();
        events.boardReset(banner, !answeredThisConnection);
        forgetInFlight();
        resendLastPose();
        return Output.NONE;
    }

    private Output resyncLine(BoardReply line, long nowNs) {
        switch (resync.onLine(line)) {
            case DROPPED -> {
                events.dropped(line);
                return Output.NONE;
            }
            case QUERY_AGAIN -> {
                return new Output(resync.query(nowNs), 0);
            }
            default -> {
                if (line instanceof BoardReply.Banner banner) {
                    boardReset(banner); // its pose goes out as the window opens again, next
                }
                events.resynchronised(line);
                resync = null;
                forgetInFlight();
                return sendWaiting(Output.NONE, nowNs);
            }
        }
    }

    private void forgetInFlight() {
        inFlight.clear();
        inFlightBytes = 0;
    }

    /**
     * The board may have reset while the link was away or just now: give it its pose again unless
     * a newer command waits; not while stopped, when a reset board without pulses is the safer state.
     */
    private void resendLastPose() {
        if (lastSent != null && waiting == null && !stopped) {
            waiting = lastSent;
        }
    }
}
