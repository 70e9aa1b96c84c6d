// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The glovearm server: {@link org.glovearm.server.GloveServer} wires the parts together (a
 * transport in front of the hub, the recording desk, the replayer, the MQTT bridge) and is the
 * in-process API that tests and the demo start; {@link org.glovearm.server.ServerConfig} holds
 * every limit and clock and hands the hub and the transports their own share of it.
 *
 * <p>May use {@code transport}, {@code bridge}, {@code hub}, {@code recording} and {@code auth};
 * only {@code cli} and {@code web} use it ({@code PackageRulesTest} checks every arrow).
 */
package org.glovearm.server;
