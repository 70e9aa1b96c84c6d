// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The MQTT bridge: every source's stream out to a broker, arm commands in from it, through the
 * HiveMQ client (its own threads). It taps the hub's stream and delivers to arms as the replayer
 * does.
 *
 * <p>May use {@code hub} (the stream tap) and {@code recording} (the arm-delivery interface
 * {@code Replayer.Target}); only the root package uses it. HiveMQ stays in this package.
 */
package org.glovearm.server.bridge;
