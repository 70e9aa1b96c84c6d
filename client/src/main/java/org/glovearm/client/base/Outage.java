// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import java.util.HashSet;
import java.util.Set;

/**
 * Which of a link's failures and recoveries deserve a log line, so that a user reading the log
 * sees one line when a link goes down, one more for each new reason, and one when it is
 * back, with how long it was away: never a line per reconnection attempt (a board unplugged for an
 * hour would otherwise write one every back-off period, 1800 lines). Pure state; the caller
 * passes the time and does the logging.
 */
public final class Outage {
    /** Reasons logged per outage at most, should a peer's messages vary without end. */
    static final int MAX_REASONS = 8;
    /** The reasons already logged in this outage; empty while the link is up. */
    private final Set<String> reasons = new HashSet<>();
    private long sinceMs;

    /**
     * A failed attempt or a lost connection at {@code nowMs}: true when it is news, the first
     * failure of an outage or a reason not yet seen in it (two reasons that take turns, as a
     * proxy before a dead server gives, are each logged once, not on every attempt).
     */
    public boolean failed(String why, long nowMs) {
        if (reasons.isEmpty()) {
            sinceMs = nowMs;
        }
        return reasons.size() < MAX_REASONS && reasons.add(why);
    }

    /** True while failures have come and no success since. */
    public boolean isDown() {
        return !reasons.isEmpty();
    }

    /**
     * Connected again at {@code nowMs}: ends the outage and returns how long it lasted, in
     * milliseconds, or -1 when there was none (a first connection, or one after a clean end).
     */
    public long recovered(long nowMs) {
        long lastedMs = isDown() ? nowMs - sinceMs : -1;
        reasons.clear();
        return lastedMs;
    }
}
