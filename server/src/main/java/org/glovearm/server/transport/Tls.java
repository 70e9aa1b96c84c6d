package org.glovearm.server.transport;

import io.netty.channel.Channel;
import io.netty.handler.ssl.OpenSsl;
import io.netty.handler.ssl.OpenSslCachingX509KeyManagerFactory;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslContextBuilder;
import io.netty.handler.ssl.SslHandler;
import io.netty.handler.ssl.SslProvider;
import java.io.IOException;
import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLException;

/**
 * TLS for the event-loop listeners, under Netty's {@code SslHandler}: BoringSSL (netty-tcnative)
 * where its native library loads, whose handshakes and records cost a fraction of the JDK's
 * (the JDK 17 provider signs and derives EC P-256 keys in Java), else the JDK's own provider.
 * Either way TLS 1.3 and 1.2 only, with the key and certificate of the {@link TlsConfig}.
 */
final class Tls {
    private static final String[] PROTOCOLS = {"TLSv1.3", "TLSv1.2"};

    static {
        // Netty's OpenSSL server reads the JDK's switch for session tickets and, unlike the JDK
        // (on by default since 13) or Mosquitto, defaults it to off. On, a reconnecting client
        // resumes (TLS 1.3 PSK with a fresh ECDHE, no 0-RTT) without the certificate check and
        // the server's signature; the ticket keys live as long as the process. Set before any
        // OpenSSL context exists, and only when the operator has not chosen.
        if (System.getProperty("jdk.tls.server.enableSessionTicketExtension") == null) {
            System.setProperty("jdk.tls.server.enableSessionTicketExtension", "true");
        }
    }

    private Tls() {
    }

    /** The provider the server's TLS runs on here. */
    static SslProvider provider() {
        return OpenSsl.isAvailable() ? SslProvider.OPENSSL : SslProvider.JDK;
    }

    /** For the start-up log. */
    static String providerName() {
        return provider() == SslProvider.OPENSSL ? OpenSsl.versionString() + " (netty-tcnative)" : "the JDK";
    }

    /** The server's context from its key store, or null when the server is plain; fails naming the key store. */
    static SslContext context(TransportConfig config) throws IOException {
        if (config.tls() == null) {
            return null;
        }
        try {
            KeyManagerFactory keys = config.tls().keyManagers();
            if (provider() == SslProvider.OPENSSL) {
                // Converts the key and chain to BoringSSL's form once, not on every handshake.
                keys = new OpenSslCachingX509KeyManagerFactory(keys);
            }
            return SslContextBuilder.forServer(keys).sslProvider(provider()).protocols(PROTOCOLS).build();
        } catch (SSLException e) {
            throw new IOException("TLS key store " + config.tls().keyStore() + ": " + e.getMessage(), e);
        }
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
