// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The client's side of the server (docs/protocol.md, TCP): {@link
 * org.glovearm.client.link.server.ServerLink} (an {@code ArmLink} that publishes as a source) and
 * {@link org.glovearm.client.link.server.ServerFeed} (an arm that follows a source into its
 * {@code ArmLink}, or an observer), each a session of {@code base.ReconnectLoop} through
 * {@link org.glovearm.client.link.server.Reconnector}; one greeted connection is a
 * {@link org.glovearm.client.link.server.ServerConnection}: plain TCP a non-blocking
 * {@link org.glovearm.client.link.server.ChannelConnection}, TLS a blocking
 * {@link org.glovearm.client.link.server.SocketConnection}; where and how:
 * {@link org.glovearm.client.link.server.ServerEndpoint}, {@link org.glovearm.client.link.server.ClientTiming},
 * {@link org.glovearm.client.link.server.WriteListener}; {@link org.glovearm.client.link.server.Replaced}
 * when another client took the name. May import the JDK (javax.net for TLS), {@code base},
 * {@code link}, common-protocol and SLF4J.
 */
package org.glovearm.client.link.server;
