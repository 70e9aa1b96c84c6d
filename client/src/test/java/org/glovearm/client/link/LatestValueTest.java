package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.atomic.AtomicReference;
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

    /**
     * The taker is woken by the put, not by its own timeout: it waits up to a minute and must be
     * done within seconds. It is already waiting when the value comes (its thread state says so),
     * so the value cannot simply be found on entry.
     */
    @Test
    void aWaitingTakerIsWokenByPutAndByPutIfEmpty() throws InterruptedException {
        for (boolean ifEmpty : new boolean[] {false, true}) {
            LatestValue<String> slot = new LatestValue<>();
            AtomicReference<String> got = new AtomicReference<>();
            Thread taker = new Thread(() -> {
                try {
                    got.set(slot.take(60_000));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }, "test-taker");
            taker.start();
            while (taker.getState() != Thread.State.TIMED_WAITING) {
                Thread.onSpinWait();
            }
            if (ifEmpty) {
                assertTrue(slot.putIfEmpty("late"));
            } else {
                assertFalse(slot.put("late"));
            }
            taker.join(20_000);
            assertFalse(taker.isAlive(), "the taker still sleeps out its minute (ifEmpty=" + ifEmpty + ")");
            assertEquals("late", got.get());
        }
    }
}
