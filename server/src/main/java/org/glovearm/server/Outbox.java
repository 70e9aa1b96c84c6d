package org.glovearm.server;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;

/**
 * What waits to be written to one client, bounded whatever the client does. Stream lines
 * ({@code cmd ...}) are kept latest-value-wins per sender: a newer command from the same sender
 * replaces the unsent one and counts a drop, so a slow reader costs at most one line per sender.
 * Replies go to a small FIFO; when it is full the client is not reading and {@link #offerReply}
 * says so. Producers never block; one writer thread takes with {@link #take}.
 */
final class Outbox {
    /** A line (or block of lines) with its LF, and when it was queued for latency. */
    record Item(String text, long queuedNanos, boolean stream) {
    }

    private final int replyCapacity;
    private final LinkedHashMap<String, Item> latestBySender = new LinkedHashMap<>();
    private final ArrayDeque<Item> replies = new ArrayDeque<>();
    private long drops;
    private boolean finishing;

    Outbox(int replyCapacity) {
        this.replyCapacity = replyCapacity;
    }

    /** Queues a sender's newest stream line; replaces (and counts) an unsent older one. */
    synchronized void offerStream(String sender, String text, long queuedNanos) {
        if (finishing) {
            return;
        }
        if (latestBySender.put(sender, new Item(text, queuedNanos, true)) != null) {
            drops++;
        }
        notifyAll();
    }

    /** Queues a reply; false when the reply queue is full (the client does not read). */
    synchronized boolean offerReply(String text) {
        if (finishing) {
            return true;
        }
        if (replies.size() >= replyCapacity) {
            return false;
        }
        replies.add(new Item(text, 0, false));
        notifyAll();
        return true;
    }

    /** Queues a last line beyond the cap; nothing more is accepted and the writer ends after it. */
    synchronized void finish(String lastText) {
        if (finishing) {
            return;
        }
        latestBySender.clear();
        if (lastText != null) {
            replies.add(new Item(lastText, 0, false));
        }
        finishing = true;
        notifyAll();
    }

    /**
     * Waits until something is queued and takes all of it, replies first. Returns an empty list
     * once {@link #finish} was called and everything before it was taken.
     */
    synchronized List<Item> take() throws InterruptedException {
        while (replies.isEmpty() && latestBySender.isEmpty() && !finishing) {
            wait();
        }
        List<Item> out = new ArrayList<>(replies.size() + latestBySender.size());
        out.addAll(replies);
        replies.clear();
        for (Iterator<Item> it = latestBySender.values().iterator(); it.hasNext(); ) {
            out.add(it.next());
            it.remove();
        }
        return out;
    }

    synchronized long drops() {
        return drops;
    }
}
