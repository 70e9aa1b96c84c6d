package org.glovearm.server.transport;

import io.netty.handler.ssl.SslContext;
import java.io.IOException;
import java.net.InetAddress;
import java.util.Map;
import org.glovearm.server.hub.Hub;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Every way clients reach the {@link Hub}, on one set of {@link EventLoops}: the TCP listener
 * (plain or TLS) and, through the {@link TransportGate}, the web app's. Netty, not a hand-driven
 * {@code SSLEngine} on a selector: see {@code docs/architecture.md}, "Transport".
 */
public final class Transports implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Transports.class);

    private final TransportConfig config;
    private final Hub hub;
    private final SslContext tls;
    private final EventLoops loops;
    private final Listener tcp;

    /** Binds the TCP listener; fails on a bad key store (naming it) or a port in use, starting no thread. */
    public Transports(TransportConfig config, Hub hub) throws IOException {
        this.config = config;
        this.hub = hub;
        this.tls = Tls.context(config);
        if (tls != null) {
            LOG.info("TLS by {}", Tls.providerName());
        }
        this.loops = new EventLoops();
        try {
            this.tcp = new Listener(loops, config.bindAddress(), config.port(), config.maxConnections(),
                    config.nanoClock(), new TcpPipelines(hub, config, tls));
        } catch (IOException | RuntimeException e) {
            loops.close(0);
            throw e;
        }
    }

    /** The TCP listener: its port and its connection counts. */
    public Transport tcp() {
        return tcp;
    }

    public TransportGate gate() {
        return new TransportGate(this);
    }

    WebListener serveWeb(InetAddress bind, int port, int maxWebSockets, int maxMessageBytes,
            Map<String, WebListener.Page> pages, Map<String, String> pageHeaders) throws IOException {
        return new WebListener(loops, hub, config, tls, bind, port, maxWebSockets, maxMessageBytes, pages, pageHeaders);
    }

    /**
     * Stops accepting on every listener, lets every connection drain its last line within the
     * close grace, cuts the rest and stops the event-loop threads.
     */
    @Override
    public void close() {
        loops.close(config.closeGraceMs());
    }
}
