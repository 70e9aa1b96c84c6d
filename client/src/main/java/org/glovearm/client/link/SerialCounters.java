// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.util.concurrent.atomic.AtomicLong;

/**
 * The serial link's counters. The streamer counts under the link's lock; any thread reads them
 * ({@link SerialArmLink#stats}, the run's summary) without it.
 */
final class SerialCounters {
    final AtomicLong submitted = new AtomicLong();
    /** Lines whose write to the device succeeded. */
    final AtomicLong sent = new AtomicLong();
    final AtomicLong acknowledged = new AtomicLong();
    final AtomicLong rejected = new AtomicLong();
    final AtomicLong superseded = new AtomicLong();
    final AtomicLong timeouts = new AtomicLong();
    final AtomicLong reconnects = new AtomicLong();
    /** Banners seen: how often the board reset (power, watchdog, DTR on open) while linked. */
    final AtomicLong boardResets = new AtomicLong();
    /** Commands dropped because the link was stopped when they were submitted or waiting. */
    final AtomicLong droppedWhileStopped = new AtomicLong();
    /** Replies that came with no line in flight. */
    final AtomicLong strayReplies = new AtomicLong();

    LinkStats stats() {
        return new LinkStats(submitted.get(), sent.get(), acknowledged.get(), rejected.get(), superseded.get(),
                timeouts.get(), reconnects.get());
    }
}
