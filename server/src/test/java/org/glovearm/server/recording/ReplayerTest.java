// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.PriorityQueue;
import java.util.concurrent.Future;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/** Replay pacing on a stepped clock: no thread, no sleep; each step's time is exact. */
class ReplayerTest {
    /** A clock the test moves and the steps that fall due as it does, in due order. */
    private static final class SteppedPacer implements Replayer.Pacer {
        private record Due(long atNanos, long seq, FutureTask<?> task) {
        }

        private final PriorityQueue<Due> queue = new PriorityQueue<>(
                Comparator.comparingLong(Due::atNanos).thenComparingLong(Due::seq));
        private long nowNanos;
        private long seq;

        long now() {
            return nowNanos;
        }

        @Override
        public Future<?> schedule(Runnable step, long delayNanos) {
            FutureTask<?> task = new FutureTask<>(step, null);
            queue.add(new Due(nowNanos + delayNanos, seq++, task));
            return task;
        }

        /** Moves the clock forward, running each step as its time comes (a cancelled one does nothing). */
        void advanceMs(long ms) {
            long target = nowNanos + TimeUnit.MILLISECONDS.toNanos(ms);
            while (!queue.isEmpty() && queue.peek().atNanos() <= target) {
                Due d = queue.poll();
                nowNanos = Math.max(nowNanos, d.atNanos());
                d.task().run();
            }
            nowNanos = target;
        }

        /** The pacer's thread was busy: the clock moves and nothing runs; overdue steps run late, at the next advance. */
        void stallMs(long ms) {
            nowNanos += TimeUnit.MILLISECONDS.toNanos(ms);
        }
    }

    private record Delivered(long atMs, String arm, String from, ArmCommand command) {
    }

    private final SteppedPacer pacer = new SteppedPacer();
    private final List<Delivered> delivered = new ArrayList<>();
    private boolean armConnected = true;
    private final Replayer replayer = new Replayer(pacer, pacer::now, (arm, from, command) -> {
        delivered.add(new Delivered(TimeUnit.NANOSECONDS.toMillis(pacer.now()), arm, from, command));
        return armConnected;
    });

    private static RecordingStore.Recording recording(String name, long... offsetsMs) {
        List<RecordingStore.Step> steps = new ArrayList<>();
        for (int i = 0; i < offsetsMs.length; i++) {
            steps.add(new RecordingStore.Step(offsetsMs[i], new ArmCommand(i, 90, 90)));
        }
        return new RecordingStore.Recording(name, "glove-1", steps);
    }

    private List<Long> times() {
        return delivered.stream().map(Delivered::atMs).toList();
    }

    @Test
    void eachStepRunsAtItsOffsetFromTheStartAndNeverEarly() {
        pacer.advanceMs(1_000);
        replayer.start(recording("wave", 0, 100, 250, 250), "arm-1");
        pacer.advanceMs(0);
        assertEquals(List.of(1_000L), times(), "the first step at once");
        pacer.advanceMs(99);
        assertEquals(1, delivered.size(), "not a millisecond early");
        pacer.advanceMs(1);
        pacer.advanceMs(150);
        assertEquals(List.of(1_000L, 1_100L, 1_250L, 1_250L), times());
        assertEquals(new Delivered(1_250, "arm-1", "wave", new ArmCommand(3, 90, 90)), delivered.get(3));
        assertFalse(replayer.isReplaying("arm-1"), "the replay ends after its last step");
    }

    @Test
    void aLateStepDoesNotPushTheRestLater() {
        replayer.start(recording("wave", 0, 100, 200, 300), "arm-1");
        pacer.advanceMs(0);
        pacer.stallMs(250);
        pacer.advanceMs(0);
        assertEquals(List.of(0L, 250L, 250L), times(), "the steps due at 100 and 200 run late, at once");
        pacer.advanceMs(50);
        assertEquals(List.of(0L, 250L, 250L, 300L), times(), "the last is due from the start, not from the late ones");
    }

    @Test
    void aNewReplayOrACancelEndsTheRunningOne() {
        replayer.start(recording("long", 0, 100, 200), "arm-1");
        pacer.advanceMs(50);
        replayer.start(recording("short", 0, 10), "arm-1");
        pacer.advanceMs(500);
        assertEquals(List.of("long", "short", "short"), delivered.stream().map(Delivered::from).toList());

        delivered.clear();
        replayer.start(recording("again", 0, 100), "arm-1");
        pacer.advanceMs(0);
        assertTrue(replayer.cancel("arm-1"));
        assertFalse(replayer.cancel("arm-1"), "nothing left to cancel");
        pacer.advanceMs(500);
        assertEquals(1, delivered.size(), "no step after the cancel");
    }

    @Test
    void anEmptyRecordingPlaysNothingAndAMissingArmOnlySkipsSteps() {
        replayer.start(recording("empty"), "arm-1");
        assertFalse(replayer.isReplaying("arm-1"));
        armConnected = false;
        replayer.start(recording("wave", 0, 10, 20), "arm-2");
        pacer.advanceMs(100);
        assertEquals(3, delivered.size(), "each step is offered even while the arm is away");
    }
}
