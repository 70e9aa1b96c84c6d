// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import org.glovearm.client.base.Clock;
import org.glovearm.protocol.ArmCommand;

/**
 * Where commands leave the client: a serial arm, the server, or a simulated twin. The capture loop
 * calls {@link #submit} once a frame; it must return at once, whatever the link is doing
 * (latest value wins when the link is busy or down).
 */
public interface ArmLink extends AutoCloseable {
    /** Hands over the newest command; never blocks on I/O. */
    void submit(ArmCommand command);

    /**
     * True when the link holds no command: none waits to be sent and none awaits its reply. A
     * caller that is about to stop waits for this so the last command is not lost.
     */
    boolean isIdle();

    /**
     * Waits, checking every 10 ms of {@code clock}, until {@link #isIdle} or until
     * {@code deadlineNs} on that clock has passed; true when idle. For a caller about to stop.
     */
    default boolean awaitIdle(Clock clock, long deadlineNs) throws InterruptedException {
        while (!isIdle()) {
            if (clock.nowNs() - deadlineNs >= 0) {
                return false;
            }
            clock.sleepNs(10_000_000L);
        }
        return true;
    }

    /**
     * Halts the arm now, where it is, ahead of anything queued: a command not yet sent is dropped
     * and commands submitted until {@link #resume} are dropped too. Never blocks on a busy link.
     * A link with no arm of its own says in its documentation what it does instead.
     */
    void stop();

    /** Lets the arm take commands again after {@link #stop}; it stays where it stopped until the next one. */
    void resume();

    /** Counters since the link was created. */
    LinkStats stats();

    /** Stops the link's threads and releases its port or socket. */
    @Override
    void close();
}
