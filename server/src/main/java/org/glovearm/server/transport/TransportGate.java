package org.glovearm.server.transport;

import java.io.IOException;
import java.net.InetAddress;
import java.util.Map;

/**
 * The doorway for listeners that live outside this package (the web app in
 * {@code org.glovearm.server.web}): they are served on the server's own event loops, through
 * its hub, with its limits, deadlines and TLS, so roles, tokens, routing, strikes and the status
 * table are the TCP listener's own.
 */
public final class TransportGate {
    private final Transports transports;

    TransportGate(Transports transports) {
        this.transports = transports;
    }

    /**
     * Serves {@code pages} (by exact path, each with {@code pageHeaders}) and the WebSocket at
     * {@link WebListener#WS_PATH} on {@code bind:port}: at most {@code maxWebSockets} WebSockets
     * (further upgrades are answered 503), messages of at most {@code maxMessageBytes} (a longer
     * one ends its WebSocket with 1009). Over TLS (https, wss) when the server has a key store.
     */
    public WebListener serveWeb(InetAddress bind, int port, int maxWebSockets, int maxMessageBytes,
            Map<String, WebListener.Page> pages, Map<String, String> pageHeaders) throws IOException {
        return transports.serveWeb(bind, port, maxWebSockets, maxMessageBytes, pages, pageHeaders);
    }
}
