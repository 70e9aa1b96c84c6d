// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RetryTest {
    @Test
    void failuresGrowTheWaitAndOnlyNewReasonsAreNews() {
        Retry r = new Retry(new Backoff(200, 5_000));
        assertEquals(new Retry.Failure(200, true), r.failed("camera gone", 1_000));
        assertEquals(new Retry.Failure(400, false), r.failed("camera gone", 1_200));
        assertEquals(new Retry.Failure(800, true), r.failed("no frame", 1_600));
        assertTrue(r.isDown());
        assertEquals(5_000, r.maxDelayMs());
        r.succeeded();
        assertEquals(1_500, r.recovered(2_500));
        assertFalse(r.isDown());
        assertEquals(-1, r.recovered(2_600), "not down: nothing to recover from");
        assertEquals(new Retry.Failure(200, true), r.failed("camera gone", 3_000), "a new outage, the shortest wait");
    }

    @Test
    void onlyALongSessionResetsTheWait() {
        Retry r = new Retry(new Backoff(100, 400));
        r.failed("x", 0);
        r.failed("x", 0);
        r.sessionEnded(399);
        assertEquals(400, r.failed("x", 0).delayMs());
        r.sessionEnded(400);
        assertEquals(100, r.failed("x", 0).delayMs());
    }
}
