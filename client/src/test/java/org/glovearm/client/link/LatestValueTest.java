// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The one-slot mailbox the server link parks commands in. */
class LatestValueTest {
    @Test
    void theNewestReplacesAnUntakenValueAndSaysSo() throws InterruptedException {
        LatestValue<String> slot = new LatestValue<>();
        assertFalse(slot.put("a"));
        assertTrue(slot.put("b"), "replaced a value nobody took");
        assertEquals("b", slot.take(0));
        assertTrue(slot.isEmpty());
        assertNull(slot.take(10), "nothing came within the wait");
    }

    @Test
    void putIfEmptyNeverReplacesAWaitingValue() throws InterruptedException {
        LatestValue<String> slot = new LatestValue<>();
        assertTrue(slot.putIfEmpty("resend"));
        assertFalse(slot.putIfEmpty("older"), "a waiting value stays");
        assertEquals("resend", slot.take(0));
        assertFalse(slot.clear(), "nothing to drop");
        assertTrue(slot.putIfEmpty("again"));
        assertTrue(slot.clear(), "there was one to drop");
        assertTrue(slot.isEmpty());
    }

    @Test
    void aTakerWaitingOnAnotherThreadGetsTheValue() throws InterruptedException {
        LatestValue<String> slot = new LatestValue<>();
        Thread producer = new Thread(() -> {
            try {
                Thread.sleep(50);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            slot.put("late");
        }, "test-producer");
        producer.start();
        assertEquals("late", slot.take(5_000));
        producer.join();
    }
}
