// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Future;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.function.LongSupplier;
import org.glovearm.protocol.ArmCommand;

/**
 * Plays recordings to arms at their original timing. Each step is scheduled against the replay's
 * start time, not the previous step, so scheduling delays do not add up over a long recording.
 * One replay per arm: a new one cancels the running one. Time is the injected clock and
 * {@link Pacer}, so tests step both instead of waiting.
 */
public final class Replayer {
    /** Runs a step after a delay: a scheduled thread in the server, a stepped clock in tests. */
    public interface Pacer {
        /**
         * Runs {@code step} once {@code delayNanos} have passed on the replayer's clock; the
         * future cancels it. Throws {@link RejectedExecutionException} once shut down.
         */
        Future<?> schedule(Runnable step, long delayNanos);
    }

    /** Where a replayed command goes; false when the arm is not connected (the step is skipped). */
    public interface Target {
        boolean deliver(String arm, String from, ArmCommand command);
    }

    /** One replay in progress; steps run on the pacer's thread only. */
    private final class Run {
        final RecordingStore.Recording recording;
        final String arm;
        final long startNanos;
        volatile boolean cancelled;
        volatile Future<?> next;

        Run(RecordingStore.Recording recording, String arm, long startNanos) {
            this.recording = recording;
            this.arm = arm;
            this.startNanos = startNanos;
        }

        void schedule(int index) {
            long dueNanos = startNanos + TimeUnit.MILLISECONDS.toNanos(recording.steps().get(index).offsetMs());
            long delayNanos = Math.max(0, dueNanos - nanoClock.getAsLong());
            try {
                next = pacer.schedule(() -> step(index), delayNanos);
            } catch (RejectedExecutionException shuttingDown) {
                running.remove(arm, this);
            }
        }

        void step(int index) {
            if (cancelled) {
                return;
            }
            target.deliver(arm, recording.name(), recording.steps().get(index).command());
            if (index + 1 < recording.steps().size()) {
                schedule(index + 1);
            } else {
                running.remove(arm, this);
            }
        }

        void cancel() {
            cancelled = true;
            Future<?> f = next;
            if (f != null) {
                f.cancel(false);
            }
        }
    }

    private final Pacer pacer;
    private final LongSupplier nanoClock;
    private final Target target;
    private final Map<String, Run> running = new ConcurrentHashMap<>();

    public Replayer(Pacer pacer, LongSupplier nanoClock, Target target) {
        this.pacer = pacer;
        this.nanoClock = nanoClock;
        this.target = target;
    }

    /** Starts playing {@code recording} to {@code arm}; an empty recording plays nothing. */
    public void start(RecordingStore.Recording recording, String arm) {
        if (recording.steps().isEmpty()) {
            return;
        }
        Run run = new Run(recording, arm, nanoClock.getAsLong());
        Run previous = running.put(arm, run);
        if (previous != null) {
            previous.cancel();
        }
        run.schedule(0);
    }

    /** Cancels the replay to {@code arm}, if one runs; no step of it is delivered afterwards. */
    public boolean cancel(String arm) {
        Run run = running.remove(arm);
        if (run == null) {
            return false;
        }
        run.cancel();
        return true;
    }

    boolean isReplaying(String arm) {
        return running.containsKey(arm);
    }

    public void cancelAll() {
        running.values().forEach(Run::cancel);
        running.clear();
    }
}
