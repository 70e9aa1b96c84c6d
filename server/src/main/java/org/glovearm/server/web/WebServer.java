package org.glovearm.server.web;

import java.io.IOException;
import java.net.URI;
import org.glovearm.server.GloveServer;
import org.glovearm.server.transport.WebListener;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The web app: serves the page at {@code /} and its WebSocket at {@code /ws} on one port, so a
 * phone needs a single address. The WebSocket speaks the TCP protocol's lines into the running
 * {@link GloveServer}: same roles, tokens, limits and event-loop threads ({@link WebListener}).
 * Started beside the TCP listener ({@code ServerMain --web-port}, or in-process by tests).
 */
public final class WebServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(WebServer.class);

    private final WebListener listener;
    private final WebConfig config;

    private WebServer(WebListener listener, WebConfig config) {
        this.listener = listener;
        this.config = config;
    }

    /**
     * Binds and serves; the page is at {@link #pageUri()}. When the GloveServer listens with TLS
     * the web app uses the same key store (https and wss), so tokens never cross the LAN in clear.
     */
    public static WebServer start(GloveServer glove, WebConfig config) throws IOException {
        WebListener listener = glove.gate().serveWeb(config.bindAddress, config.port, config.maxClients,
                config.maxMessageBytes, StaticPages.load(), StaticPages.HEADERS);
        WebServer web = new WebServer(listener, config);
        LOG.info("glovearm web app on {}", web.pageUri());
        return web;
    }

    public int port() {
        return listener.port();
    }

    /** The page's address on the bound interface. */
    public URI pageUri() {
        String host = config.bindAddress.getHostAddress();
        return URI.create((listener.secure() ? "https://" : "http://") + (host.contains(":") ? "[" + host + "]" : host)
                + ":" + port() + "/");
    }

    /** WebSockets open right now. */
    public int openWebSockets() {
        return listener.openWebSockets();
    }

    /** Stops serving: open WebSockets are cut (the GloveServer's own close says goodbye first). */
    @Override
    public void close() {
        listener.close();
    }
}
