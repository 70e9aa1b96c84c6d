// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.net.InetAddress;
import java.util.Objects;

/**
 * Where the web app listens and how much it accepts. The protocol's own limits (line length,
 * idle and handshake time, strikes, reply queue) come from the {@code GloveServer} it bridges to.
 */
public final class WebConfig {
    /** The port {@code ServerMain} serves the page on when asked to without a number. */
    public static final int DEFAULT_PORT = 8077;

    final InetAddress bindAddress;
    final int port;
    final int maxClients;
    final int maxMessageBytes;

    private WebConfig(InetAddress bindAddress, int port, int maxClients, int maxMessageBytes) {
        this.bindAddress = Objects.requireNonNull(bindAddress, "bindAddress");
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("port " + port + " outside 0..65535");
        }
        if (maxClients <= 0) {
            throw new IllegalArgumentException("maxClients must be positive: " + maxClients);
        }
        this.port = port;
        this.maxClients = maxClients;
        this.maxMessageBytes = maxMessageBytes;
    }

    /**
     * Serves on {@code bindAddress:port} (0 = any free port) to at most 64 browsers. Messages
     * above 4 KiB end the WebSocket with status 1009; shorter ones that break the 256-byte line
     * cap get the TCP protocol's {@code error:3}, like an over-long TCP line.
     */
    public static WebConfig of(InetAddress bindAddress, int port) {
        return new WebConfig(bindAddress, port, 64, 4096);
    }

    /** The same, with another cap on open WebSockets (further upgrades are answered 503). */
    public WebConfig withMaxClients(int max) {
        return new WebConfig(bindAddress, port, max, maxMessageBytes);
    }
}
