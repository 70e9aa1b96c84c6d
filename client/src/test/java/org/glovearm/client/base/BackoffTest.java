// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class BackoffTest {
    private static List<Long> next(Backoff b, int n) {
        List<Long> delays = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            delays.add(b.nextDelayMs());
        }
        return delays;
    }

    @Test
    void doublesUpToTheMaximumAndResetsAfterASuccess() {
        Backoff b = new Backoff(100, 500);
        assertEquals(List.of(100L, 200L, 400L, 500L, 500L), next(b, 5));
        b.reset();
        assertEquals(List.of(100L, 200L), next(b, 2));
    }

    @Test
    void onlyASessionThatLastedTheMaximumCountsAsASuccess() {
        Backoff b = new Backoff(100, 500);
        next(b, 3);
        b.sessionEnded(499); // opened, then failed at once: the wait goes on growing
        assertEquals(500L, b.nextDelayMs()); // 100, 200, 400 came before
        b.sessionEnded(500);
        assertEquals(100L, b.nextDelayMs());
    }

    @Test
    void refusesBoundsThatCannotWork() {
        assertThrows(IllegalArgumentException.class, () -> new Backoff(0, 100));
        assertThrows(IllegalArgumentException.class, () -> new Backoff(200, 100));
    }
}
