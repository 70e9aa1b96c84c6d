// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.io.IOException;
import java.net.URI;
import java.time.Duration;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import javax.net.ssl.SSLContext;
import org.eclipse.jetty.http.HttpStatus;
import org.eclipse.jetty.server.ConnectionFactory;
import org.eclipse.jetty.server.HttpConfiguration;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.SecureRequestCustomizer;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.server.ServerConnector;
import org.eclipse.jetty.server.SslConnectionFactory;
import org.eclipse.jetty.util.ssl.SslContextFactory;
import org.eclipse.jetty.util.thread.QueuedThreadPool;
import org.eclipse.jetty.util.thread.ScheduledExecutorScheduler;
import org.eclipse.jetty.websocket.server.ServerUpgradeRequest;
import org.eclipse.jetty.websocket.server.ServerUpgradeResponse;
import org.eclipse.jetty.websocket.server.ServerWebSocketContainer;
import org.eclipse.jetty.websocket.server.WebSocketUpgradeHandler;
import org.glovearm.server.GloveServer;
import org.glovearm.server.transport.TransportGate;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The web app: serves the page at {@code /} and its WebSocket at {@code /ws} on one port, so a
 * phone needs a single address. The WebSocket speaks the TCP protocol's lines through a
 * {@link TransportGate} into the running {@link GloveServer}: same roles, tokens and limits.
 * Started beside the TCP listener ({@code ServerMain --web-port}, or in-process by tests).
 */
public final class WebServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(WebServer.class);
    /** How often the protocol's handshake and idle deadlines are checked. */
    private static final long DEADLINE_CHECK_MS = 250;

    private final Server jetty;
    private final ServerConnector connector;
    private final ScheduledExecutorService timer;
    private final Set<WebSocketEndpoint> endpoints = ConcurrentHashMap.newKeySet();
    private final AtomicLong nextId = new AtomicLong();
    private final TransportGate gate;
    private final WebConfig config;
    private final boolean secure;

    private WebServer(WebConfig config, TransportGate gate, SSLContext tls) {
        this.gate = gate;
        this.config = config;
        this.secure = tls != null;
        QueuedThreadPool threads = new QueuedThreadPool(16, 2);
        threads.setName("glovearm-web-http");
        this.jetty = new Server(threads, new ScheduledExecutorScheduler("glovearm-web-scheduler", false), null);
        this.connector = secure ? new ServerConnector(jetty, 1, 1, https(tls)) : new ServerConnector(jetty, 1, 1);
        connector.setHost(config.bindAddress.getHostAddress());
        connector.setPort(config.port);
        jetty.addConnector(connector);
        WebSocketUpgradeHandler upgrades = WebSocketUpgradeHandler.from(jetty, this::configure);
        upgrades.setHandler(new StaticPages());
        jetty.setHandler(upgrades);
        this.timer = Executors.newSingleThreadScheduledExecutor(r -> new Thread(r, "glovearm-web-timer"));
    }

    /**
     * Binds and serves; the page is at {@link #pageUri()}. When the GloveServer listens with TLS
     * the web app uses the same key store (https and wss), so tokens never cross the LAN in clear.
     */
    public static WebServer start(GloveServer glove, WebConfig config) throws IOException {
        TransportGate gate = glove.gate();
        WebServer web = new WebServer(config, gate, gate.tlsContext());
        try {
            web.jetty.start();
        } catch (Exception e) {
            web.close();
            throw new IOException("cannot serve the web app on " + config.bindAddress.getHostAddress() + ":"
                    + config.port + ": " + e.getMessage(), e);
        }
        web.timer.scheduleWithFixedDelay(web::checkDeadlines, DEADLINE_CHECK_MS, DEADLINE_CHECK_MS, TimeUnit.MILLISECONDS);
        LOG.info("glovearm web app on {}", web.pageUri());
        return web;
    }

    /** TLS (the JDK's, from the GloveServer's context) under HTTP/1.1, which the WebSocket upgrade needs. */
    private static ConnectionFactory[] https(SSLContext tls) {
        SslContextFactory.Server ssl = new SslContextFactory.Server();
        ssl.setSslContext(tls);
        HttpConfiguration http = new HttpConfiguration();
        http.addCustomizer(new SecureRequestCustomizer());
        return new ConnectionFactory[] {new SslConnectionFactory(ssl, "http/1.1"), new HttpConnectionFactory(http)};
    }

    public int port() {
        return connector.getLocalPort();
    }

    /** True when the page is served over TLS (https and wss). */
    public boolean secure() {
        return secure;
    }

    /** The page's address on the bound interface. */
    public URI pageUri() {
        String host = config.bindAddress.getHostAddress();
        return URI.create((secure ? "https://" : "http://") + (host.contains(":") ? "[" + host + "]" : host) + ":" + port() + "/");
    }

    /** WebSockets open right now. */
    public int openWebSockets() {
        return endpoints.size();
    }

    private void configure(ServerWebSocketContainer container) {
        container.setMaxTextMessageSize(config.maxMessageBytes);
        container.setMaxBinaryMessageSize(config.maxMessageBytes);
        container.setMaxFrameSize(config.maxMessageBytes);
        // A backstop only: the protocol's own idle deadline (error:17) fires first.
        container.setIdleTimeout(Duration.ofMillis(gate.idleTimeoutMs() + gate.closeGraceMs()));
        container.addMapping("/ws", this::create);
    }

    /**
     * Refuses the upgrade with 503 when the cap is reached (the check races only with upgrades in
     * the same instant, so the cap can be passed by at most the number of Jetty threads).
     * Origins are not checked: a page elsewhere cannot know the role tokens, and anonymous
     * observers, where allowed, may read from anywhere anyway.
     */
    private Object create(ServerUpgradeRequest request, ServerUpgradeResponse response,
            org.eclipse.jetty.util.Callback callback) {
        if (endpoints.size() >= config.maxClients) {
            response.setStatus(HttpStatus.SERVICE_UNAVAILABLE_503);
            callback.succeeded();
            return null;
        }
        return new WebSocketEndpoint(gate, timer, nextId.incrementAndGet(), endpoints);
    }

    private void checkDeadlines() {
        for (WebSocketEndpoint e : endpoints) {
            e.checkDeadline();
        }
    }

    /** Stops serving: open WebSockets are cut (the GloveServer's own close says goodbye first). */
    @Override
    public void close() {
        try {
            jetty.stop();
        } catch (Exception e) {
            LOG.warn("stopping the web app: {}", e.toString());
        }
        timer.shutdownNow();
    }
}
