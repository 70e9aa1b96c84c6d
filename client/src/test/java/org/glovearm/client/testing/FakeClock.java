package org.glovearm.client.testing;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.capture.Clock;

/** A clock that moves only when told, or when someone sleeps on it; remembers every sleep. */
public final class FakeClock implements Clock {
    private long nowNs;
    private final List<Long> sleepsMs = new ArrayList<>();

    @Override
    public synchronized long nowNs() {
        return nowNs;
    }

    @Override
    public synchronized void sleepNs(long ns) {
        if (ns > 0) {
            sleepsMs.add(ns / 1_000_000);
            nowNs += ns;
        }
    }

    public synchronized void advanceMs(long ms) {
        nowNs += ms * 1_000_000;
    }

    public synchronized List<Long> sleepsMs() {
        return List.copyOf(sleepsMs);
    }
}
