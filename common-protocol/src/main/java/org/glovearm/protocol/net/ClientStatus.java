// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

/**
 * One row of the status table. {@code follow} is {@code -} for clients that follow nobody.
 * Latencies are the server's own: from reading a source's line to writing it to this client.
 * {@code stopped} is true for an arm a controller stopped (always false for other roles).
 */
public record ClientStatus(String name, Role role, String follow, long messagesIn, long messagesOut,
        long drops, long latencyP50Us, long latencyP99Us, long latencyMaxUs, boolean stopped) {
}
