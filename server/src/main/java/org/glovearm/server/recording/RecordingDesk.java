// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.LongAdder;
import org.glovearm.protocol.ArmCommand;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * All recording I/O, on one thread of its own ({@code glovearm-recording}), so that a slow or
 * stalled disk never delays a delivery: the hub's threads (the selector loop among them) only
 * queue work here and never wait for it. Recorded commands are buffered and flushed whenever
 * the queue runs empty, so a busy recording costs few writes and an idle one is on disk at once.
 *
 * <p>The queue is bounded. Recorded commands beyond {@code appendCapacity} waiting are dropped
 * from the recording (counted in {@link #droppedLines}, logged once per recording and at its
 * stop); requests (start, replay reads, listings) beyond {@link #MAX_QUEUED_REQUESTS} are
 * refused with {@link Refused.Reason#BUSY} (counted in {@link #refusedRequests}). A stop is
 * always queued: there is at most one per recording. Answers come back as futures completed on
 * the desk's thread.
 */
public final class RecordingDesk implements AutoCloseable {
    /** Recorded commands that may wait for the disk: at 30 Hz, about two minutes of one source. */
    public static final int DEFAULT_APPEND_CAPACITY = 4096;
    /** Starts, replay reads and listings that may wait; a controller asks for these by hand. */
    static final int MAX_QUEUED_REQUESTS = 64;
    /** How long {@link #close} waits for the disk to take the last lines before it gives up. */
    static final long CLOSE_WAIT_MS = 2_000;

    private static final Logger LOG = LoggerFactory.getLogger(RecordingDesk.class);

    /** Why the desk refused a request without touching the disk. */
    public static final class Refused extends IOException {
        public enum Reason { BUSY, ALREADY_RECORDING, NOT_RECORDING }

        private final Reason reason;

        Refused(Reason reason, String message) {
            super(message);
            this.reason = reason;
        }

        public Reason reason() {
            return reason;
        }
    }

    /** What a stop reports: the recording's name and the lines it holds. */
    public record Stopped(String name, long lines) {
    }

    /**
     * One line of the {@code recordings} list: good lines, and for a damaged file how many lines
     * were skipped, the first of them and what is wrong with it (null when none).
     */
    public record Entry(String name, int lines, long durationMs, int badLines, RecordingStore.BadLine firstBad) {
        static Entry of(RecordingStore.Recording r) {
            return new Entry(r.name(), r.steps().size(), r.durationMs(), r.badLineCount(),
                    r.badLines().isEmpty() ? null : r.badLines().get(0));
        }
    }

    /** One recording in progress. The fields past {@code source} belong to the desk's thread. */
    private static final class Active {
        final String name;
        final String source;
        final AtomicLong dropped = new AtomicLong();
        RecordingStore.Recorder recorder;
        long firstNanos;
        long lines;
        boolean closed;

        Active(String name, String source) {
            this.name = name;
            this.source = source;
        }
    }

    private static final Runnable END = () -> {
    };

    private final RecordingStore store;
    private final int appendCapacity;
    private final BlockingQueue<Runnable> queue = new LinkedBlockingQueue<>();
    private final AtomicInteger queuedAppends = new AtomicInteger();
    private final AtomicInteger queuedRequests = new AtomicInteger();
    private final Map<String, Active> active = new ConcurrentHashMap<>();
    /** Recordings written since the last flush; the desk's thread only. */
    private final Set<Active> unflushed = new HashSet<>();
    private final LongAdder droppedLines = new LongAdder();
    private final LongAdder refusedRequests = new LongAdder();
    private final Thread thread;
    private volatile boolean closing;

    public RecordingDesk(RecordingStore store, int appendCapacity) {
        if (appendCapacity <= 0) {
            throw new IllegalArgumentException("appendCapacity must be positive: " + appendCapacity);
        }
        this.store = store;
        this.appendCapacity = appendCapacity;
        this.thread = new Thread(this::run, "glovearm-recording");
        thread.setDaemon(true);
        thread.start();
    }

    /**
     * Starts recording {@code source} as {@code name}: commands appended from now on are kept.
     * Completes with the name once the file exists, or fails (name taken, disk error, refused).
     */
    public CompletableFuture<String> start(String source, String name) {
        Active a = new Active(name, source);
        if (closing) {
            return refused(Refused.Reason.BUSY, "the server is shutting down");
        }
        if (active.putIfAbsent(source, a) != null) {
            return refused(Refused.Reason.ALREADY_RECORDING, source + " is already being recorded");
        }
        CompletableFuture<String> done = new CompletableFuture<>();
        if (!request(() -> open(a, done))) {
            active.remove(source, a);
            return refused(Refused.Reason.BUSY, "the recording disk is busy");
        }
        return done;
    }

    /** True while {@code source} is being recorded. */
    public boolean isRecording(String source) {
        return active.containsKey(source);
    }

    /**
     * Keeps a routed command of {@code source}, stamped {@code nowNanos}, if it is being
     * recorded. Never blocks: with the queue full the command is dropped from the recording.
     */
    public void append(String source, long nowNanos, ArmCommand command) {
        Active a = active.get(source);
        if (a == null) {
            return;
        }
        if (queuedAppends.incrementAndGet() > appendCapacity) {
            queuedAppends.decrementAndGet();
            droppedLines.increment();
            if (a.dropped.getAndIncrement() == 0) {
                LOG.warn("recording {} of {}: the disk is behind by {} lines; dropping lines until it catches up",
                        a.name, source, appendCapacity);
            }
            return;
        }
        queue.add(() -> {
            queuedAppends.decrementAndGet();
            write(a, nowNanos, command);
        });
    }

    /** Stops recording {@code source}; completes once its file is closed. */
    public CompletableFuture<Stopped> stop(String source) {
        Active a = active.remove(source);
        if (a == null) {
            return refused(Refused.Reason.NOT_RECORDING, source + " is not being recorded");
        }
        CompletableFuture<Stopped> done = new CompletableFuture<>();
        queue.add(() -> {
            close(a);
            done.complete(new Stopped(a.name, a.lines));
        });
        return done;
    }

    /** Reads a recording (for a replay). */
    public CompletableFuture<RecordingStore.Recording> read(String name) {
        CompletableFuture<RecordingStore.Recording> done = new CompletableFuture<>();
        if (!request(() -> {
            try {
                RecordingStore.Recording r = store.read(name);
                warnOfDamage(r);
                done.complete(r);
            } catch (IOException e) {
                done.completeExceptionally(e);
            }
        })) {
            return refused(Refused.Reason.BUSY, "the recording disk is busy");
        }
        return done;
    }

    /** Logs each skipped line of a damaged recording (the first few: the rest as a count). */
    private static void warnOfDamage(RecordingStore.Recording r) {
        for (RecordingStore.BadLine bad : r.badLines()) {
            LOG.warn("recording {}: skipping line {}: {}", r.name(), bad.line(), bad.detail());
        }
        if (r.badLineCount() > r.badLines().size()) {
            LOG.warn("recording {}: skipping {} more damaged lines", r.name(), r.badLineCount() - r.badLines().size());
        }
    }

    /**
     * Lists every recording file, sorted by name; a damaged one is listed with its good lines and
     * what is wrong, one without a recording header with no lines.
     */
    public CompletableFuture<List<Entry>> list() {
        CompletableFuture<List<Entry>> done = new CompletableFuture<>();
        if (!request(() -> {
            try {
                List<Entry> entries = new ArrayList<>();
                for (String name : store.names()) {
                    try {
                        entries.add(Entry.of(store.read(name)));
                    } catch (IOException unreadable) {
                        LOG.warn("unreadable recording: {}", unreadable.getMessage());
                        entries.add(new Entry(name, 0, 0, 1,
                                new RecordingStore.BadLine(1, "no_header", unreadable.getMessage())));
                    }
                }
                done.complete(entries);
            } catch (IOException e) {
                done.completeExceptionally(e);
            }
        })) {
            return refused(Refused.Reason.BUSY, "the recording disk is busy");
        }
        return done;
    }

    /** Recorded commands dropped because the disk was behind. */
    public long droppedLines() {
        return droppedLines.sum();
    }

    /** Requests refused because too many were waiting for the disk. */
    public long refusedRequests() {
        return refusedRequests.sum();
    }

    /**
     * Closes every recording and ends the thread, waiting at most {@link #CLOSE_WAIT_MS} for
     * the disk; the server's shutdown calls it. Later requests are refused.
     */
    @Override
    public void close() {
        closing = true;
        for (String source : new ArrayList<>(active.keySet())) {
            stop(source);
        }
        queue.add(END);
        try {
            thread.join(CLOSE_WAIT_MS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (thread.isAlive()) {
            LOG.warn("the recording disk did not answer within {} ms; recordings may lack their last lines",
                    CLOSE_WAIT_MS);
            thread.interrupt();
        }
    }

    private boolean request(Runnable task) {
        if (closing) {
            refusedRequests.increment();
            return false;
        }
        if (queuedRequests.incrementAndGet() > MAX_QUEUED_REQUESTS) {
            queuedRequests.decrementAndGet();
            refusedRequests.increment();
            return false;
        }
        queue.add(() -> {
            queuedRequests.decrementAndGet();
            task.run();
        });
        return true;
    }

    private static <T> CompletableFuture<T> refused(Refused.Reason reason, String message) {
        return CompletableFuture.failedFuture(new Refused(reason, message));
    }

    private void run() {
        try {
            while (true) {
                Runnable task = queue.take();
                if (task == END) {
                    break;
                }
                try {
                    task.run();
                } catch (RuntimeException e) {
                    LOG.error("recording task failed", e);
                }
                if (queue.isEmpty()) {
                    flush();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        flush();
    }

    private void open(Active a, CompletableFuture<String> done) {
        try {
            a.recorder = store.create(a.name, a.source);
            done.complete(a.name);
        } catch (IOException e) {
            active.remove(a.source, a);
            a.closed = true;
            done.completeExceptionally(e);
        }
    }

    private void write(Active a, long nowNanos, ArmCommand command) {
        if (a.closed || a.recorder == null) {
            return;
        }
        if (a.lines == 0) {
            a.firstNanos = nowNanos;
        }
        try {
            a.recorder.write(new RecordingStore.Step(TimeUnit.NANOSECONDS.toMillis(nowNanos - a.firstNanos), command));
            a.lines++;
            unflushed.add(a);
        } catch (IOException e) {
            fail(a, e);
        }
    }

    private void flush() {
        for (Active a : new ArrayList<>(unflushed)) { // a failing flush removes its recording
            if (!a.closed) {
                try {
                    a.recorder.flush();
                } catch (IOException e) {
                    fail(a, e);
                }
            }
        }
        unflushed.clear();
    }

    /** A recording whose file fails stops; the source's stream goes on unrecorded. */
    private void fail(Active a, IOException e) {
        LOG.warn("recording {} of {} stopped: {}", a.name, a.source, e.toString());
        active.remove(a.source, a);
        close(a);
    }

    private void close(Active a) {
        if (a.closed) {
            return;
        }
        a.closed = true;
        unflushed.remove(a);
        if (a.dropped.get() > 0) {
            LOG.warn("recording {} of {} lacks {} lines the disk was too slow to take", a.name, a.source, a.dropped.get());
        }
        if (a.recorder == null) {
            return;
        }
        try {
            a.recorder.close();
        } catch (IOException e) {
            LOG.warn("closing recording {}: {}", a.name, e.toString());
        }
    }
}
