// SPDX-License-Identifier: GPL-3.0-or-later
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
    void aBurstOfExactlyTheCapacityAtOneInstantIsForgivenAndOneMoreTrips() {
        StrikeBucket b = new StrikeBucket(3, 1.0);
        assertFalse(b.strike(5 * SECOND));
        assertFalse(b.strike(5 * SECOND));
        assertFalse(b.strike(5 * SECOND), "capacity strikes is the most forgiven, not already too many");
        assertTrue(b.strike(5 * SECOND));
    }

    @Test
    void theLeakForgivesOneStrikePerSecondAtItsRate() {
        StrikeBucket b = new StrikeBucket(3, 2.0);
        for (int i = 0; i < 3; i++) {
            assertFalse(b.strike(0));
        }
        // Just over half a second at 2 per second leaks one strike: room for one more, not two.
        long later = SECOND / 2 + 1_000;
        assertFalse(b.strike(later));
        assertTrue(b.strike(later));
    }

    @Test
    void aLongQuietSpellEmptiesTheBucketButBanksNoCredit() {
        StrikeBucket b = new StrikeBucket(3, 1.0);
        for (int i = 0; i < 3; i++) {
            assertFalse(b.strike(0));
        }
        long later = 1000 * SECOND;
        for (int i = 0; i < 3; i++) {
            assertFalse(b.strike(later));
        }
        assertTrue(b.strike(later), "a thousand quiet seconds do not buy a thousand strikes");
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
