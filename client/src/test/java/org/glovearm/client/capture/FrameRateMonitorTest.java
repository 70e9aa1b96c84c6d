// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import org.junit.jupiter.api.Test;

class FrameRateMonitorTest {
    /** Feeds frames at {@code fps} for {@code seconds}; returns the last window's warning, if any. */
    private static Optional<String> feed(FrameRateMonitor m, double fps, int seconds, long[] t) {
        Optional<String> last = Optional.empty();
        for (int i = 0; i < fps * seconds; i++) {
            Optional<String> w = m.frameAt(t[0]);
            if (w.isPresent()) {
                last = w;
            }
            t[0] += Math.round(1e9 / fps);
        }
        return last;
    }

    @Test
    void aSteadyPromisedRateRaisesNothing() {
        FrameRateMonitor m = new FrameRateMonitor(30, 1000);
        assertEquals(Optional.empty(), feed(m, 30, 3, new long[] {0}));
        assertEquals(30, m.lastFps(), 0.5);
    }

    @Test
    void aHalvedRateIsReported() {
        FrameRateMonitor m = new FrameRateMonitor(30, 1000);
        long[] t = {0};
        feed(m, 30, 2, t);
        Optional<String> w = feed(m, 15, 2, t);
        assertTrue(w.isPresent() && w.get().contains("15.0 fps, not the 30.0"), w.toString());
    }

    @Test
    void noRateBeforeTheFirstWindow() {
        FrameRateMonitor m = new FrameRateMonitor(30, 1000);
        assertEquals(Optional.empty(), m.frameAt(0));
        assertTrue(Double.isNaN(m.lastFps()));
    }
}
