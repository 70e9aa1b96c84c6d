// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

/**
 * How clients reach the {@link Hub}. Plain TCP runs on {@link NioTransport} (one selector thread
 * for every connection, so a thousand observers cost no thousand threads); TLS runs on
 * {@link ThreadedTransport} (the JDK's {@code SSLSocket}, two threads per connection), which
 * keeps TLS the JDK's own code instead of a hand-driven {@code SSLEngine}.
 */
public interface Transport extends AutoCloseable {
    int port();

    /** Connections open right now, greeted or not. */
    int openConnections();

    /** Connections refused at the cap. */
    long refusedConnections();

    /** Stops accepting, lets every connection drain its last line within the grace period, cuts the rest. */
    @Override
    void close();
}
