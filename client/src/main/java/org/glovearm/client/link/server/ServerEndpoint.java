package org.glovearm.client.link.server;

import java.util.Objects;
import javax.net.SocketFactory;
import javax.net.ssl.SSLSocketFactory;
import org.glovearm.protocol.net.NetCodec;

/**
 * Where and as whom a client connects to the glovearm server: host, port, this client's name,
 * the token of its role (null for an anonymous observer) and the socket factory ({@link
 * SocketFactory#getDefault()} for plain TCP, an {@link SSLSocketFactory} for TLS).
 */
public record ServerEndpoint(String host, int port, String name, String token, SocketFactory sockets) {
    public ServerEndpoint {
        Objects.requireNonNull(host, "host");
        Objects.requireNonNull(sockets, "sockets");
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

    /** Plain TCP. */
    public static ServerEndpoint plain(String host, int port, String name, String token) {
        return new ServerEndpoint(host, port, name, token, SocketFactory.getDefault());
    }

    @Override
    public String toString() {
        return name + "@" + host + ":" + port; // never the token
    }
}
