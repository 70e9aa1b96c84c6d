// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

/**
 * Waits between reconnection attempts: {@code minMs}, doubling up to {@code maxMs}, back to
 * {@code minMs} after a success. Pure state; the caller does the waiting. The links call a
 * session a success only once it has lasted the maximum wait ({@link #sessionEnded}): a port or
 * server that opens and fails at once is then retried ever more slowly, not every {@code minMs}
 * (a serial open resets an Arduino-class board).
 */
public final class Backoff {
    private final long minMs;
    private final long maxMs;
    private long nextMs;

    public Backoff(long minMs, long maxMs) {
        if (minMs <= 0 || maxMs < minMs) {
            throw new IllegalArgumentException("back-off needs 0 < min <= max, got " + minMs + ".." + maxMs);
        }
        this.minMs = minMs;
        this.maxMs = maxMs;
        this.nextMs = minMs;
    }

    /** The wait before the next attempt; each call doubles the following one. */
    public long nextDelayMs() {
        long delayMs = nextMs;
        nextMs = Math.min(maxMs, nextMs * 2);
        return delayMs;
    }

    /** The longest wait, which the waits grow to. */
    public long maxMs() {
        return maxMs;
    }

    public void reset() {
        nextMs = minMs;
    }

    /** Resets when a session that ended had lasted at least the maximum wait: it was a good one. */
    public void sessionEnded(long lastedMs) {
        if (lastedMs >= maxMs) {
            reset();
        }
    }
}
