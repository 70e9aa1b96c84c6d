// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.IOException;
import org.glovearm.protocol.BoardReply;

/**
 * The resynchronisation after a reply timeout, as a pure state machine: late replies may still
 * come, so the link sends the status query {@code ?} and drops every line up to its report, then
 * sends {@code ?} a second time and drops every line up to the second report. The status query is
 * a real-time byte the board answers at once, but it can overtake replies: the firmware reports
 * first and then answers the lines complete in its ring. Since {@code ?} is written after every
 * line in flight, those lines are all in the ring when the board sees it, and it answers them
 * right after the first report, in the same pass of its main loop. The second query is answered
 * after all of them: no reply to a line in flight can come after the second report.
 *
 * <p>A banner ends it at once: the reset emptied the board's ring, so no reply to a line in flight
 * can follow, and the board sends no pulses until it gets its pose again. Waiting on for a report
 * to a query the reset swallowed would leave the servos limp for the whole status timeout,
 * sagging under the arm's weight.
 *
 * <p>Each report may take {@code timeoutNs}; a query unanswered that long is sent again, and
 * {@link #MAX_QUERIES} unanswered queries in a row mean the board is gone.
 */
final class Resync {
    /** Unanswered status queries in a row after which the board counts as gone. */
    static final int MAX_QUERIES = 3;
    static final byte[] STATUS_QUERY = {'?'};

    /** What a line did to the resynchronisation. */
    enum Step {
        /** A late reply or chatter: dropped, still waiting. */
        DROPPED,
        /** The first report came: send the second query ({@link #query}). */
        QUERY_AGAIN,
        /** The second report or a banner came: the FIFO can be forgotten and the window opened. */
        DONE
    }

    /** The board answered no status query {@link #MAX_QUERIES} times running. */
    static final class Silent extends IOException {
        Silent() {
            super("board answers no status query");
        }
    }

    private final long timeoutNs;
    private boolean firstReportSeen;
    private int unanswered;
    private long deadlineNs;

    Resync(long timeoutNs) {
        this.timeoutNs = timeoutNs;
    }

    /** Sends a status query at {@code nowNs}: the bytes to write. */
    byte[] query(long nowNs) {
        unanswered++;
        deadlineNs = nowNs + timeoutNs;
        return STATUS_QUERY;
    }

    Step onLine(BoardReply line) {
        if (line instanceof BoardReply.Banner) {
            return Step.DONE;
        }
        if (!(line instanceof BoardReply.Status)) {
            return Step.DROPPED;
        }
        if (firstReportSeen) {
            return Step.DONE;
        }
        firstReportSeen = true;
        unanswered = 0;
        return Step.QUERY_AGAIN;
    }

    /**
     * Time passes: once the query has waited {@code timeoutNs}, the bytes of another; none before.
     *
     * @throws Silent when the last of {@link #MAX_QUERIES} queries went unanswered
     */
    byte[] onTick(long nowNs) throws Silent {
        if (nowNs - deadlineNs < 0) {
            return new byte[0];
        }
        if (unanswered >= MAX_QUERIES) {
            throw new Silent();
        }
        return query(nowNs);
    }

    long deadlineNs() {
        return deadlineNs;
    }
}
