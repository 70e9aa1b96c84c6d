// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import org.glovearm.client.testing.FakeClock;
import org.junit.jupiter.api.Test;

/** The links' one reconnect loop, run on the caller's thread with a clock that moves only when slept on. */
class ReconnectLoopTest {
    private final FakeClock clock = new FakeClock();
    private final List<String> log = new ArrayList<>();
    private final ReconnectLoop loop = new ReconnectLoop(clock, new Backoff(100, 800), new ReconnectLoop.Log() {
        @Override
        public void down(String why, long delayMs, long maxDelayMs) {
            log.add("down " + why + " " + delayMs + "/" + maxDelayMs);
        }

        @Override
        public void retrying(String why, long delayMs) {
            log.add("retry " + why + " " + delayMs);
        }
    });

    /** A session per element: "fail:why" fails to connect, "serve:ms:why" serves ms then ends, "end" ends the loop. */
    private void runScript(String... script) {
        Iterator<String> steps = List.of(script).iterator();
        loop.run(connected -> {
            String[] step = steps.next().split(":");
            switch (step[0]) {
                case "fail":
                    return step[1];
                case "serve":
                    connected.run();
                    clock.advanceMs(Long.parseLong(step[1]));
                    return step[2];
                default:
                    return null;
            }
        }, () -> !steps.hasNext());
    }

    @Test
    void failedAttemptsBackOffDoublingToTheMaximumAndAreLoggedOncePerReason() {
        runScript("fail:refused", "fail:refused", "fail:refused", "fail:refused", "fail:unknown host", "fail:refused",
                "end");
        assertEquals(List.of(100L, 200L, 400L, 800L, 800L, 800L), clock.sleepsMs());
        assertEquals(List.of("down refused 100/800", "retry refused 200", "retry refused 400", "retry refused 800",
                "down unknown host 800/800", "retry refused 800"), log);
        assertTrue(loop.retry().isDown());
        assertEquals(3100, loop.retry().recovered(loop.nowMs()), "down since the first failure, at 0 ms");
    }

    @Test
    void aSessionThatLastedTheLongestWaitResetsTheBackOffAShortOneDoesNot() {
        runScript("fail:a", "fail:a", "serve:799:lost", "serve:800:lost", "end");
        assertEquals(List.of(100L, 200L, 400L, 100L), clock.sleepsMs());
    }

    @Test
    void aSessionThatEndsTheLoopIsNotRetried() {
        runScript("fail:a", "end", "fail:never");
        assertEquals(List.of(100L), clock.sleepsMs());
        assertEquals(List.of("down a 100/800"), log);
    }

    @Test
    void aClosedLoopNeitherLogsNorWaits() {
        boolean[] closed = {false};
        loop.run(connected -> {
            connected.run();
            closed[0] = true;
            return "closed";
        }, () -> closed[0]);
        assertEquals(List.of(), clock.sleepsMs());
        assertEquals(List.of(), log, "a stop is no outage");
    }

    @Test
    void anInterruptEndsTheLoopAndKeepsTheThreadsFlag() {
        loop.run(connected -> {
            throw new InterruptedException();
        }, () -> false);
        assertTrue(Thread.interrupted(), "flag kept (and cleared here)");
        assertEquals(List.of(), clock.sleepsMs());
    }
}
