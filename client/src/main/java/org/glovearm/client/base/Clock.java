// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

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

    /**
     * CPU time the calling thread has used, nanoseconds from an arbitrary origin: beside
     * {@link #nowNs()} it tells a slow frame that worked from one whose thread waited for a core.
     */
    long threadCpuNs();

    /** The JVM's monotonic clock, {@link Thread#sleep} and the thread's CPU time. */
    Clock SYSTEM = new Clock() {
        private final java.lang.management.ThreadMXBean threads =
                java.lang.management.ManagementFactory.getThreadMXBean();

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

        @Override
        public long threadCpuNs() {
            return threads.getCurrentThreadCpuTime();
        }
    };
}
