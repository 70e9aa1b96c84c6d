// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

/**
 * Counters of a link. {@code acknowledged} counts replies that confirmed a command ({@code ok});
 * {@code rejected} counts {@code error:N} replies; {@code superseded} counts commands replaced by a
 * newer one before they could be sent (latest value wins).
 */
public record LinkStats(long submitted, long sent, long acknowledged, long rejected, long superseded,
        long timeouts, long reconnects) {
    /** The counters in words, as the client prints them at the end of a run. */
    public String summary() {
        // submitted > the run's new commands puzzles a reader unless the line says why.
        return String.format("submitted %d, sent %d, acknowledged %d, rejected %d, superseded %d, timeouts %d,"
                + " reconnects %d (submitted: new commands and keep-alive re-sends of the last one while the hand"
                + " rests; superseded: replaced by a newer one before going out)", submitted, sent, acknowledged,
                rejected, superseded, timeouts, reconnects);
    }
}
