package org.glovearm.server;

import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;

/**
 * What waits to be written to one client, bounded whatever the client does. Stream lines
 * ({@code cmd ...}) are kept per sender, at most {@code streamDepth} of them: when a newer
 * command arrives on a full slot the oldest unsent one is dropped and counted (latest value
 * wins). An arm has depth 1, so it only ever gets the newest pose; an observer keeps a few so a
 * drawn trace survives a scheduling hiccup. A slow reader costs at most depth lines per sender.
 * Replies go to a small FIFO; when it is full the client is not reading and {@link #offerReply}
 * says so. Producers never block. A writer thread waits in {@link #take}; a selector loop instead
 * gets {@code onReady} when the box turns non-empty and takes with {@link #poll}.
 */
final class Outbox {
    /**
     * A line (or block of lines) with its LF, as bytes, and when it was queued for latency. A
     * routed line is encoded once and the same array shared by every client's outbox.
     */
    record Item(byte[] bytes, long queuedNanos, boolean stream) {
        String text() {
            return new String(bytes, StandardCharsets.ISO_8859_1);
        }
    }

    private final int replyCapacity;
    private int streamDepth;
    private final LinkedHashMap<String, ArrayDeque<Item>> streamBySender = new LinkedHashMap<>();
    private int streamCount;
    private final ArrayDeque<Item> replies = new ArrayDeque<>();
    private long drops;
    private boolean finishing;
    private boolean signalled;
    private final Runnable onReady;

    /** @param onReady called (under this box's lock, so it must only enqueue) when the box turns non-empty or finishes */
    Outbox(int replyCapacity, int streamDepth, Runnable onReady) {
        this.replyCapacity = replyCapacity;
        this.onReady = onReady;
        streamDepth(streamDepth);
    }

    Outbox(int replyCapacity, int streamDepth) {
        this(replyCapacity, streamDepth, null);
    }

    /** Sets how many lines per sender are kept; the hub sets it once the client's role is known. */
    synchronized void streamDepth(int depth) {
        if (depth < 1) {
            throw new IllegalArgumentException("stream depth must be at least 1: " + depth);
        }
        this.streamDepth = depth;
    }

    /** Queues a sender's newest stream line; on a full slot drops (and counts) the oldest unsent one. */
    synchronized void offerStream(String sender, byte[] line, long queuedNanos) {
        if (finishing) {
            return;
        }
        ArrayDeque<Item> slot = streamBySender.computeIfAbsent(sender, k -> new ArrayDeque<>(Math.min(streamDepth, 4)));
        if (slot.size() == streamDepth) {
            slot.removeFirst();
            drops++;
        } else {
            streamCount++;
        }
        slot.addLast(new Item(line, queuedNanos, true));
        signal();
    }

    /** Queues a reply; false when the reply queue is full (the client does not read). */
    synchronized boolean offerReply(String text) {
        if (finishing) {
            return true;
        }
        if (replies.size() >= replyCapacity) {
            return false;
        }
        replies.add(new Item(text.getBytes(StandardCharsets.ISO_8859_1), 0, false));
        signal();
        return true;
    }

    /** Queues a last line beyond the cap; nothing more is accepted and the writer ends after it. */
    synchronized void finish(String lastText) {
        if (finishing) {
            return;
        }
        streamBySender.clear();
        streamCount = 0;
        if (lastText != null) {
            replies.add(new Item(lastText.getBytes(StandardCharsets.ISO_8859_1), 0, false));
        }
        finishing = true;
        signalled = false;
        signal();
    }

    /** Wakes the consumer once per empty-to-non-empty turn, not once per line. */
    private void signal() {
        if (signalled) {
            return;
        }
        signalled = true;
        notifyAll();
        if (onReady != null) {
            onReady.run();
        }
    }

    /**
     * Waits until something is queued and takes all of it, replies first. Returns an empty list
     * once {@link #finish} was called and everything before it was taken.
     */
    synchronized List<Item> take() throws InterruptedException {
        while (replies.isEmpty() && streamCount == 0 && !finishing) {
            wait();
        }
        return poll();
    }

    /** Takes everything queued without waiting, replies first; empty when nothing is queued. */
    synchronized List<Item> poll() {
        signalled = false;
        if (replies.isEmpty() && streamCount == 0) {
            return List.of();
        }
        List<Item> out = new ArrayList<>(replies.size() + streamCount);
        out.addAll(replies);
        replies.clear();
        for (Iterator<ArrayDeque<Item>> it = streamBySender.values().iterator(); it.hasNext(); ) {
            out.addAll(it.next());
            it.remove();
        }
        streamCount = 0;
        return out;
    }

    /** True once {@link #finish} was called and everything was taken. */
    synchronized boolean drained() {
        return finishing && replies.isEmpty() && streamCount == 0;
    }

    synchronized long drops() {
        return drops;
    }
}
