/**
 * How clients reach the hub, every connection on Netty's event loops
 * ({@link org.glovearm.server.transport.Transports}): the TCP listener, plain or TLS
 * ({@link org.glovearm.server.transport.LineChannel}), and the web app's HTTP and WebSocket port
 * ({@link org.glovearm.server.transport.WebListener}, opened through the
 * {@link org.glovearm.server.transport.TransportGate}). They frame bytes into lines, hand them to
 * a {@code ClientProtocol}, write what each client's outbox holds and share out the connection
 * slots ({@link org.glovearm.server.transport.Admission}); they know nothing of roles or routing.
 *
 * <p>May use {@code hub} only; the limits come as a {@link org.glovearm.server.transport.TransportConfig},
 * never the root's {@code ServerConfig}. Netty stays in this package.
 */
package org.glovearm.server.transport;
