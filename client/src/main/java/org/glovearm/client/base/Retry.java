// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

/**
 * What to do when a link or the camera went away, one policy for all of them: how long to wait
 * before the next attempt ({@link Backoff}) and whether the failure is news for the log
 * ({@link Outage}). Pure state; the caller passes the time, waits and logs. {@link ReconnectLoop}
 * runs it for the links' threads; the client's state machine steps it for the camera.
 */
public final class Retry {
    /** The wait before the next attempt, and whether this failure deserves a warning. */
    public record Failure(long delayMs, boolean news) {
    }

    private final Backoff backoff;
    private final Outage outage = new Outage();

    public Retry(Backoff backoff) {
        this.backoff = backoff;
    }

    /** An attempt failed or a session ended at {@code nowMs} because of {@code why}. */
    public Failure failed(String why, long nowMs) {
        long delayMs = backoff.nextDelayMs();
        return new Failure(delayMs, outage.failed(why, nowMs));
    }

    /** A session that had lasted {@code lastedMs} ended: a long one resets the back-off. */
    public void sessionEnded(long lastedMs) {
        backoff.sessionEnded(lastedMs);
    }

    /** The peer delivered (a camera's frame): the next failure waits the shortest time again. */
    public void succeeded() {
        backoff.reset();
    }

    /** True while failures have come and the peer is not back. */
    public boolean isDown() {
        return outage.isDown();
    }

    /** The peer is back at {@code nowMs}: how long it was away, ms, or -1 when it was not. */
    public long recovered(long nowMs) {
        return outage.recovered(nowMs);
    }

    /** The longest wait, for the log's "then at most N ms apart". */
    public long maxDelayMs() {
        return backoff.maxMs();
    }
}
