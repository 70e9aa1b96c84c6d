package org.glovearm.server.transport;

import io.netty.channel.Channel;
import io.netty.handler.ssl.ClientAuth;
import io.netty.handler.ssl.JdkSslContext;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslHandler;
import java.io.IOException;

/** TLS for the event-loop listeners: the JDK's own TLS ({@link TlsConfig}) driven by Netty's {@code SslHandler}. */
final class Tls {
    private Tls() {
    }

    /** The server's context from its key store, or null when the server is plain; fails naming the key store. */
    static SslContext context(TransportConfig config) throws IOException {
        return config.tls() == null ? null : new JdkSslContext(config.tls().serverContext(), false, ClientAuth.NONE);
    }

    /**
     * One connection's handler. The handshake must end within the hello deadline; a close_notify
     * that the peer does not take is given up after the close grace, like any last line.
     */
    static SslHandler handler(SslContext context, Channel ch, TransportConfig config) {
        SslHandler h = context.newHandler(ch.alloc());
        h.setHandshakeTimeoutMillis(config.handshakeTimeoutMs());
        h.setCloseNotifyFlushTimeoutMillis(config.closeGraceMs());
        return h;
    }
}
