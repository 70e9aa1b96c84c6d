package org.glovearm.client.app;

/**
 * Waits between reconnection attempts: {@code minMs}, doubling up to {@code maxMs}, back to
 * {@code minMs} after a success. Pure state; the caller does the waiting.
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

    public void reset() {
        nextMs = minMs;
    }
}
