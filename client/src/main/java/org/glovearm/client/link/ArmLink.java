package org.glovearm.client.link;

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

    /** Counters since the link was created. */
    LinkStats stats();

    /** Stops the link's threads and releases its port or socket. */
    @Override
    void close();
}
