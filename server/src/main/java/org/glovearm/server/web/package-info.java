// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The web app: Jetty 12 serves the static page and a WebSocket whose messages are the TCP
 * protocol's lines; each socket reaches the hub through a
 * {@link org.glovearm.server.transport.TransportGate.Channel}, so roles, tokens, limits and
 * routing are the TCP server's own.
 *
 * <p>May use the root package (the running {@code GloveServer} and its gate) and {@code transport};
 * only {@code cli} uses it. Jetty stays in this package.
 */
package org.glovearm.server.web;
