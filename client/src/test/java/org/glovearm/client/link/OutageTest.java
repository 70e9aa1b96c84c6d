package org.glovearm.client.link;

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
        assertTrue(o.failed("device vanished", 5_300), "a reason that comes back after another is news");
        assertTrue(o.isDown());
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
}
