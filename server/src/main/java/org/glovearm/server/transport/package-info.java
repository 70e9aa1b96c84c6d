// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * How clients reach the hub: {@link org.glovearm.server.transport.NioTransport} (plain TCP, one
 * selector thread), {@link org.glovearm.server.transport.ThreadedTransport} with
 * {@link org.glovearm.server.transport.Connection} (TLS over the JDK's {@code SSLSocket}), and
 * {@link org.glovearm.server.transport.TransportGate} for transports that live elsewhere (the
 * WebSocket). They frame bytes into lines, hand them to a {@code ClientProtocol} and write what
 * each client's outbox holds; they know nothing of roles or routing.
 *
 * <p>May use {@code hub} only; the limits come as a {@link org.glovearm.server.transport.TransportConfig},
 * never the root's {@code ServerConfig}.
 */
package org.glovearm.server.transport;
