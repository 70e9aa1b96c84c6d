// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import org.glovearm.client.link.SerialArmLink;

/** Waits, boundedly, for a serial link's acknowledgements. */
final class SerialArmLinkAwait {
    private SerialArmLinkAwait() {
    }

    static void acknowledged(SerialArmLink link, long count) throws InterruptedException {
        long deadlineNs = System.nanoTime() + 5_000_000_000L;
        while (link.stats().acknowledged() < count) {
            if (System.nanoTime() > deadlineNs) {
                throw new AssertionError("link acknowledged " + link.stats().acknowledged() + " of " + count);
            }
            Thread.sleep(2);
        }
    }
}
