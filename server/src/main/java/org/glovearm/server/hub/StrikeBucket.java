// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

/**
 * Decides when a client has sent too many bad lines: a leaky bucket that gains one strike per bad
 * line and leaks {@code leakPerSecond}. Passing a burst of {@code capacity} strikes disconnects;
 * an occasional mistake never does. Time is passed in, so tests step it.
 */
final class StrikeBucket {
    private final double capacity;
    private final double leakPerNano;
    private double level;
    private long lastNanos;
    private boolean started;

    StrikeBucket(int capacity, double leakPerSecond) {
        this.capacity = capacity;
        this.leakPerNano = leakPerSecond / 1e9;
    }

    /** Adds a strike at {@code nowNanos}; true when the client should now be disconnected. */
    synchronized boolean strike(long nowNanos) {
        if (started) {
            level = Math.max(0, level - (nowNanos - lastNanos) * leakPerNano);
        }
        started = true;
        lastNanos = nowNanos;
        level += 1;
        return level > capacity;
    }
}
