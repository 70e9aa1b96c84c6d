// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import java.util.function.BooleanSupplier;

/**
 * The connect / serve / back off loop of every link's thread (the serial arm, the server link and
 * feed): run one session, note how long it lasted, wait the back-off, again, until closed. The
 * policy is {@link Retry}'s; the time and the waits are the injected {@link Clock}'s; what a
 * session is, and the words of the log, belong to the link.
 */
public final class ReconnectLoop {
    /** One connection's life: connect, serve until it ends, close. */
    @FunctionalInterface
    public interface Session {
        /**
         * Connects and serves until the connection ends; calls {@code connected.run()} once it is
         * up (its serving time counts from then). Returns why it ended, for the log, or null to
         * end the loop for good.
         *
         * @throws InterruptedException to end the loop (the link is closing)
         */
        String run(Runnable connected) throws InterruptedException;
    }

    /** The loop's two log lines: the link words them. */
    public interface Log {
        /** News: the first failure of an outage, or a new reason. */
        void down(String why, long delayMs, long maxDelayMs);

        /** One more attempt failed for a reason already logged. */
        void retrying(String why, long delayMs);
    }

    private final Clock clock;
    private final Retry retry;
    private final Log log;

    public ReconnectLoop(Clock clock, Backoff backoff, Log log) {
        this.clock = clock;
        this.retry = new Retry(backoff);
        this.log = log;
    }

    /** The outage state, for a session that decides when its peer counts as back. */
    public Retry retry() {
        return retry;
    }

    /** Milliseconds on the loop's clock. */
    public long nowMs() {
        return clock.nowNs() / 1_000_000;
    }

    /** Runs sessions until {@code closed} or a session ends the loop; returns on the caller's thread. */
    public void run(Session session, BooleanSupplier closed) {
        while (!closed.getAsBoolean()) {
            long[] servedFromMs = {-1};
            String why;
            try {
                why = session.run(() -> servedFromMs[0] = nowMs());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            if (why == null) {
                return;
            }
            if (servedFromMs[0] >= 0) {
                retry.sessionEnded(nowMs() - servedFromMs[0]);
            }
            if (closed.getAsBoolean()) {
                return;
            }
            Retry.Failure f = retry.failed(why, nowMs());
            if (f.news()) {
                log.down(why, f.delayMs(), retry.maxDelayMs());
            } else {
                log.retrying(why, f.delayMs());
            }
            try {
                clock.sleepNs(f.delayMs() * 1_000_000L);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }
}
