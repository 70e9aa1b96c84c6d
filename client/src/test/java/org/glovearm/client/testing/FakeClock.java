// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.base.Clock;

/**
 * A clock that moves only when told, or when someone sleeps on it; remembers every sleep. Its
 * threads never wait for a core: their CPU time is the time the clock has moved, less the sleeps.
 */
public final class FakeClock implements Clock {
    private long nowNs;
    private long sleptNs;
    private final List<Long> sleepsMs = new ArrayList<>();
    private Runnable afterSleep = () -> { };

    @Override
    public synchronized long nowNs() {
        return nowNs;
    }

    @Override
    public synchronized void sleepNs(long ns) {
        if (ns > 0) {
            sleepsMs.add(ns / 1_000_000);
            nowNs += ns;
            sleptNs += ns;
            afterSleep.run();
        }
    }

    /** Runs {@code action} after every sleep, as another thread acting while this one sleeps. */
    public synchronized void afterEachSleep(Runnable action) {
        afterSleep = action;
    }

    @Override
    public synchronized long threadCpuNs() {
        return nowNs - sleptNs;
    }

    public synchronized void advanceMs(long ms) {
        nowNs += ms * 1_000_000;
    }

    public synchronized List<Long> sleepsMs() {
        return List.copyOf(sleepsMs);
    }
}
