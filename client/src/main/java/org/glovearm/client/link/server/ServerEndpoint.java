// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.util.Objects;
import javax.net.SocketFactory;
import javax.net.ssl.SSLSocketFactory;
import org.glovearm.protocol.net.NetCodec;

/**
 * Where and as whom a client connects to the glovearm server: host, port, this client's name,
 * the token of its role (null for an anonymous observer), the socket factory and who is told of
 * every line written ({@link WriteListener#NONE} unless latency is measured).
 *
 * <p>With {@link SocketFactory#getDefault()} the connection is plain TCP over a non-blocking
 * channel, which lets {@link ServerLink} write on its caller's thread without ever blocking it.
 * Any other factory (an {@link SSLSocketFactory} for TLS) gives a blocking socket from that
 * factory, written only by the link's own thread.
 */
public record ServerEndpoint(String host, int port, String name, String token, SocketFactory sockets,
        WriteListener writes) {
    public ServerEndpoint {
        Objects.requireNonNull(host, "host");
        Objects.requireNonNull(sockets, "sockets");
        Objects.requireNonNull(writes, "writes");
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("port " + port + " outside 1..65535");
        }
        if (!NetCodec.isValidName(name)) {
            throw new IllegalArgumentException("'" + name + "' is not a valid client name");
        }
        if (token != null && !NetCodec.isValidToken(token)) {
            throw new IllegalArgumentException("malformed token");
        }
    }

    /** An endpoint whose writes nobody measures. */
    public ServerEndpoint(String host, int port, String name, String token, SocketFactory sockets) {
        this(host, port, name, token, sockets, WriteListener.NONE);
    }

    /** Plain TCP. */
    public static ServerEndpoint plain(String host, int port, String name, String token) {
        return new ServerEndpoint(host, port, name, token, SocketFactory.getDefault());
    }

    /** The same endpoint, with every written line reported to {@code listener}. */
    public ServerEndpoint withWrites(WriteListener listener) {
        return new ServerEndpoint(host, port, name, token, sockets, listener);
    }

    /** True for plain TCP (the default factory), which connects over a non-blocking channel. */
    public boolean isPlainTcp() {
        return sockets == SocketFactory.getDefault();
    }

    @Override
    public String toString() {
        return name + "@" + host + ":" + port; // never the token
    }
}
