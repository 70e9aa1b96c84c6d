package org.glovearm.server.transport;

/** A listening port of the {@link Transports}, as the server reports it. */
public interface Transport {
    int port();

    /** Connections open right now, greeted or not. */
    int openConnections();

    /** Connections refused at the cap. */
    long refusedConnections();
}
