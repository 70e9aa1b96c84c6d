// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.time.Clock;
import java.util.function.LongSupplier;

/**
 * The hub's limits and clocks, as {@code ServerConfig} sets them (see its builder for what each
 * means). A record of its own so that the hub and the transports below the server's root need not
 * import the root's configuration.
 */
public record HubConfig(boolean allowAnonymousObservers, long idleTimeoutMs, long handshakeTimeoutMs,
        int observerStreamDepth, int strikeBurst, double strikesLeakPerSecond, LongSupplier nanoClock,
        Clock wallClock) {
}
