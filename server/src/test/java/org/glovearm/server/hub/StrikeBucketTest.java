package org.glovearm.server.hub;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class StrikeBucketTest {
    private static final long SECOND = 1_000_000_000L;

    @Test
    void aBurstBeyondCapacityTrips() {
        StrikeBucket b = new StrikeBucket(3, 1.0);
        assertFalse(b.strike(0));
        assertFalse(b.strike(1));
        assertFalse(b.strike(2));
        assertTrue(b.strike(3));
    }

    @Test
    void occasionalMistakesLeakAwayAndNeverTrip() {
        StrikeBucket b = new StrikeBucket(3, 1.0);
        for (int i = 0; i < 1000; i++) {
            assertFalse(b.strike(i * 2 * SECOND), "strike " + i);
        }
    }

    @Test
    void aSteadyStreamFasterThanTheLeakTripsEventually() {
        StrikeBucket b = new StrikeBucket(3, 1.0);
        boolean tripped = false;
        for (int i = 0; i < 100 && !tripped; i++) {
            tripped = b.strike(i * SECOND / 2);
        }
        assertTrue(tripped);
    }
}
