// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

/**
 * Timing of a server client, in milliseconds: how long a connect and the welcome may take, and
 * the back-off between attempts, doubling from {@code minBackoffMs} up to {@code maxBackoffMs}.
 */
public record ClientTiming(int connectTimeoutMs, long minBackoffMs, long maxBackoffMs) {
    public static final ClientTiming DEFAULT = new ClientTiming(3_000, 100, 5_000);

    public ClientTiming {
        if (connectTimeoutMs <= 0 || minBackoffMs <= 0 || maxBackoffMs < minBackoffMs) {
            throw new IllegalArgumentException("timing must be positive with min <= max backoff");
        }
    }
}
