// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

import java.net.InetAddress;
import java.util.function.LongSupplier;
import org.glovearm.server.hub.HubConfig;

/**
 * What the transports need of {@code ServerConfig} (see its builder for what each value means):
 * where to listen, the connection cap, queue and close limits, TLS, and the hub's limits whose
 * deadlines the transports enforce. {@code tls} is null for plain TCP.
 */
public record TransportConfig(InetAddress bindAddress, int port, int maxConnections, int replyQueueCapacity,
        long closeGraceMs, TlsConfig tls, HubConfig hub) {

    public long idleTimeoutMs() {
        return hub.idleTimeoutMs();
    }

    public long handshakeTimeoutMs() {
        return hub.handshakeTimeoutMs();
    }

    public LongSupplier nanoClock() {
        return hub.nanoClock();
    }
}
