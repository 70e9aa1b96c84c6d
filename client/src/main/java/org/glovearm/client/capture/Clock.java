package org.glovearm.client.capture;

/**
 * Time as the client's loops see it: a monotonic reading and a way to wait. Injected everywhere a
 * loop paces itself or backs off, so tests step time instead of sleeping and replays are
 * deterministic.
 */
public interface Clock {
    /** Monotonic time, nanoseconds from an arbitrary origin. */
    long nowNs();

    /** Waits {@code ns} nanoseconds (nothing when {@code ns <= 0}). */
    void sleepNs(long ns) throws InterruptedException;

    /** The JVM's monotonic clock and {@link Thread#sleep}. */
    Clock SYSTEM = new Clock() {
        @Override
        public long nowNs() {
            return System.nanoTime();
        }

        @Override
        public void sleepNs(long ns) throws InterruptedException {
            if (ns > 0) {
                Thread.sleep(ns / 1_000_000, (int) (ns % 1_000_000));
            }
        }
    };
}
