/**
 * The web app: the static page's files and headers ({@code StaticPages}) and the web app's limits
 * ({@code WebConfig}), served with a WebSocket whose messages are the TCP protocol's lines by
 * {@link org.glovearm.server.transport.WebListener} on the server's own event loops, reached
 * through its {@link org.glovearm.server.transport.TransportGate}; so roles, tokens, limits and
 * routing are the TCP server's own.
 *
 * <p>May use the root package (the running {@code GloveServer} and its gate) and {@code transport};
 * only {@code cli} uses it.
 */
package org.glovearm.server.web;
