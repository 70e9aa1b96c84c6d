package org.glovearm.client.link;

/**
 * Which of a link's failures and recoveries deserve a log line, so that a user reading the log
 * sees one line when a link goes down, one more only when the reason changes, and one when it is
 * back, with how long it was away: never a line per reconnection attempt (a board unplugged for an
 * hour would otherwise write one every back-off period, 1800 lines). Pure state; the caller
 * passes the time and does the logging.
 */
public final class Outage {
    private String reason;
    private long sinceMs;

    /**
     * A failed attempt or a lost connection at {@code nowMs}: true when it is news, the first
     * failure of an outage or a reason other than the last one logged.
     */
    public boolean failed(String why, long nowMs) {
        if (reason == null) {
            sinceMs = nowMs;
        } else if (reason.equals(why)) {
            return false;
        }
        reason = why;
        return true;
    }

    /** True while failures have come and no success since. */
    public boolean isDown() {
        return reason != null;
    }

    /**
     * Connected again at {@code nowMs}: ends the outage and returns how long it lasted, in
     * milliseconds, or -1 when there was none (a first connection, or one after a clean end).
     */
    public long recovered(long nowMs) {
        long lastedMs = isDown() ? nowMs - sinceMs : -1;
        reason = null;
        return lastedMs;
    }
}
