// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;

/**
 * What waits to be written to one client, bounded whatever the client does. Stream lines
 * ({@code cmd ...}) are kept per sender, at most {@code streamDepth} of them: when a newer
 * command arrives on a full slot the oldest unsent one is dropped and counted (latest value
 * wins). An arm has depth 1, so it only ever gets the newest pose; an observer keeps a few so a
 * drawn trace survives a scheduling hiccup. A slow reader costs at most depth lines per sender.
 * Stream lines are handed to the writer in the order they arrived, whatever their sender (an arm
 * fed by a glove and a controller ends on the newer of the two). Replies go to a small FIFO,
 * written before the stream lines taken with them; when it is full the client is not reading and
 * {@link #offerReply} says so. Producers never block. A writer thread waits in {@link #take}; a selector loop instead
 * gets {@code onReady} when the box turns non-empty and takes with {@link #poll}.
 */
public final class Outbox {
    /**
     * A line (or block of lines) with its LF, as bytes, and when it was queued for latency. A
     * routed line is encoded once and the same array shared by every client's outbox. {@code seq}
     * numbers stream lines in their order of arrival in this box (0 for replies); {@code list} is
     * the kind of a list reply ({@code status}, {@code recordings}), null for any other line.
     */
    public record Item(byte[] bytes, long queuedNanos, boolean stream, long seq, String list) {
        public String text() {
            return new String(bytes, StandardCharsets.ISO_8859_1);
        }
    }

    /**
     * Bytes of unsent replies beyond which the client counts as not reading, whatever their
     * number; one reply is always taken, however long (a status list of a thousand clients is
     * about 150 KB).
     */
    static final int MAX_REPLY_BYTES = 1 << 20;

    private final int replyCapacity;
    private long replyBytes;
    private int streamDepth;
    private final LinkedHashMap<String, ArrayDeque<Item>> streamBySender = new LinkedHashMap<>();
    private int streamCount;
    /** The next stream line's arrival number. */
    private long nextSeq;
    private final ArrayDeque<Item> replies = new ArrayDeque<>();
    private long drops;
    private boolean finishing;
    private boolean held;
    /** The newest stream line handed to the writer: what the client was last sent. */
    private byte[] lastStreamTaken;
    private boolean signalled;
    private final Runnable onReady;

    /** @param onReady called (under this box's lock, so it must only enqueue) when the box turns non-empty or finishes */
    public Outbox(int replyCapacity, int streamDepth, Runnable onReady) {
        this.replyCapacity = replyCapacity;
        this.onReady = onReady;
        streamDepth(streamDepth);
    }

    public Outbox(int replyCapacity, int streamDepth) {
        this(replyCapacity, streamDepth, null);
    }

    /** Sets how many lines per sender are kept; the hub sets it once the client's role is known. */
    synchronized void streamDepth(int depth) {
        if (depth < 1) {
            throw new IllegalArgumentException("stream depth must be at least 1: " + depth);
        }
        this.streamDepth = depth;
    }

    /**
     * Queues a sender's newest stream line; on a full slot drops (and counts) the oldest unsent one.
     * Returns false, queuing nothing, while the stream is held or the box is finishing.
     */
    synchronized boolean offerStream(String sender, byte[] line, long queuedNanos) {
        if (finishing || held) {
            return false;
        }
        ArrayDeque<Item> slot = streamBySender.computeIfAbsent(sender, k -> new ArrayDeque<>(Math.min(streamDepth, 4)));
        if (slot.size() == streamDepth) {
            slot.removeFirst();
            drops++;
        } else {
            streamCount++;
        }
        slot.addLast(new Item(line, queuedNanos, true, ++nextSeq, null));
        signal();
        return true;
    }

    /**
     * What {@link #hold} did: whether its reply was queued (false: the client does not read),
     * whether unsent stream lines were dropped, and then the stream line the client was really
     * sent last (null if none).
     */
    record Held(boolean replied, boolean droppedUnsent, byte[] lastSent) {
    }

    /**
     * Holds the stream (a stopped arm): drops every unsent stream line, uncounted, and queues
     * {@code text} as a reply, in one step, so no stream line can be written after it until
     * {@link #release}.
     */
    synchronized Held hold(String text) {
        held = true;
        boolean dropped = streamCount > 0;
        streamBySender.clear();
        streamCount = 0;
        return new Held(offerReply(text), dropped, lastStreamTaken);
    }

    /** Lets stream lines in again after {@link #hold}, queuing {@code text} as a reply first. */
    synchronized boolean release(String text) {
        held = false;
        return offerReply(text);
    }

    synchronized boolean held() {
        return held;
    }

    /**
     * Queues a reply; false when the reply queue is full, in lines or in bytes (the client does
     * not read).
     */
    synchronized boolean offerReply(String text) {
        return offerReply(text, null);
    }

    /** Queues a list reply of kind {@code list}; see {@link #listIsNewestReply}. */
    synchronized boolean offerList(String list, String text) {
        return offerReply(text, list);
    }

    /**
     * True when the newest unsent reply is a list of this kind: a new request for the same list
     * is then answered by it (the client did nothing between the two requests that has a reply,
     * and the list is written as soon as the client reads), instead of building and queuing
     * another, so a peer pipelining {@code status} lines costs one list per write, not per line.
     */
    synchronized boolean listIsNewestReply(String list) {
        Item newest = replies.peekLast();
        return newest != null && list.equals(newest.list());
    }

    private boolean offerReply(String text, String list) {
        if (finishing) {
            return true;
        }
        byte[] bytes = text.getBytes(StandardCharsets.ISO_8859_1);
        if (replies.size() >= replyCapacity || (!replies.isEmpty() && replyBytes + bytes.length > MAX_REPLY_BYTES)) {
            return false;
        }
        replies.add(new Item(bytes, 0, false, 0, list));
        replyBytes += bytes.length;
        signal();
        return true;
    }

    /** Queues a last line beyond the cap; nothing more is accepted and the writer ends after it. */
    public synchronized void finish(String lastText) {
        if (finishing) {
            return;
        }
        streamBySender.clear();
        streamCount = 0;
        if (lastText != null) {
            replies.add(new Item(lastText.getBytes(StandardCharsets.ISO_8859_1), 0, false, 0, null));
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
    public synchronized List<Item> take() throws InterruptedException {
        while (replies.isEmpty() && streamCount == 0 && !finishing) {
            wait();
        }
        return poll();
    }

    /**
     * Takes everything queued without waiting: replies first, then the stream lines of every
     * sender merged in their order of arrival; empty when nothing is queued.
     */
    public synchronized List<Item> poll() {
        signalled = false;
        if (replies.isEmpty() && streamCount == 0) {
            return List.of();
        }
        List<Item> out = new ArrayList<>(replies.size() + streamCount);
        out.addAll(replies);
        replies.clear();
        replyBytes = 0;
        int firstStream = out.size();
        for (Iterator<ArrayDeque<Item>> it = streamBySender.values().iterator(); it.hasNext(); ) {
            out.addAll(it.next());
            it.remove();
        }
        // Each slot is in arrival order already; a replaced line keeps no place of its sender's first one.
        out.subList(firstStream, out.size()).sort(Comparator.comparingLong(Item::seq));
        if (streamCount > 0) {
            lastStreamTaken = out.get(out.size() - 1).bytes();
        }
        streamCount = 0;
        return out;
    }

    /** True once {@link #finish} was called and everything was taken. */
    public synchronized boolean drained() {
        return finishing && replies.isEmpty() && streamCount == 0;
    }

    /** Replies queued and not yet taken by the writer; for tests. */
    public synchronized int queuedReplies() {
        return replies.size();
    }

    synchronized long drops() {
        return drops;
    }
}
