// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class OutageTest {
    @Test
    void theFirstFailureAndEachNewReasonAreNewsRepeatsAreNot() {
        Outage o = new Outage();
        assertTrue(o.failed("device vanished", 1_000));
        assertTrue(o.failed("port is not there", 1_100));
        assertFalse(o.failed("port is not there", 1_300));
        assertFalse(o.failed("port is not there", 3_300));
        assertTrue(o.isDown());
    }

    @Test
    void reasonsThatTakeTurnsAreEachNewsOnce() {
        Outage o = new Outage(); // a proxy before a dead server: reset, then closed before the welcome, ...
        assertTrue(o.failed("lost", 0));
        assertTrue(o.failed("reset", 100));
        assertTrue(o.failed("closed before welcoming", 300));
        for (int i = 0; i < 10; i++) {
            assertFalse(o.failed(i % 2 == 0 ? "reset" : "closed before welcoming", 700 + i * 5_000L));
        }
    }

    @Test
    void aRecoveryTellsHowLongTheOutageLastedAndEndsIt() {
        Outage o = new Outage();
        assertEquals(-1, o.recovered(500), "no outage before the first connection");
        o.failed("refused", 1_000);
        o.failed("refused", 1_200);
        assertEquals(2_500, o.recovered(3_500));
        assertFalse(o.isDown());
        assertEquals(-1, o.recovered(4_000));
        assertTrue(o.failed("refused", 5_000), "the next outage is news again, whatever its reason");
        assertEquals(100, o.recovered(5_100));
    }

    @Test
    void reasonsThatNeverRepeatStopBeingNewsAfterAFew() {
        Outage o = new Outage();
        int news = 0;
        for (int i = 0; i < 100; i++) {
            news += o.failed("stalled with " + i + " bytes queued", i) ? 1 : 0;
        }
        assertEquals(Outage.MAX_REASONS, news);
    }
}
