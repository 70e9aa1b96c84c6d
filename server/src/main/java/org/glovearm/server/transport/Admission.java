package org.glovearm.server.transport;

import io.netty.channel.Channel;
import io.netty.util.AttributeKey;
import java.net.InetAddress;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.Map;

/**
 * A listener's connection slots, and who may take one from whom. Every open connection holds a
 * slot; one that has not finished its hello is "unwelcomed". While slots are free anyone gets
 * one. When none is free, a newcomer takes the slot of an unwelcomed connection of a remote
 * address that holds the most unwelcomed slots (among those, the oldest that has sent nothing,
 * else the oldest), provided that address holds more of them than the newcomer's own: an
 * address can never displace its own connections or a lighter address's, only one hoarding more. So tokenless sockets from one place cannot lock out a client from anywhere else, sockets
 * spread over many addresses give way to a client that speaks before they do, and a welcomed
 * client never loses its slot; when every slot is welcomed the newcomer is refused as before.
 * Pure bookkeeping under one lock: the caller closes what it is told to.
 */
final class Admission {
    /** One slot. */
    static final class Ticket {
        final InetAddress address;
        final Channel channel;
        /** Set on the first byte from the peer (before any TLS): a silent socket gives way first. */
        volatile boolean heard;
        private boolean welcomed;
        private boolean released;
        /** What the connection is told when its slot is taken (plain TCP: an error line); null: just closed. */
        volatile Runnable onDisplaced;

        Ticket(InetAddress address, Channel channel) {
            this.address = address;
            this.channel = channel;
        }
    }

    static final AttributeKey<Ticket> TICKET = AttributeKey.valueOf("glovearm.admission");

    private final int slots;
    private int used;
    /** Unwelcomed tickets, oldest first. */
    private final LinkedHashSet<Ticket> unwelcomed = new LinkedHashSet<>();
    private final Map<InetAddress, Integer> unwelcomedByAddress = new HashMap<>();

    Admission(int slots) {
        this.slots = slots;
    }

    /** What {@link #enter} decided: the newcomer's ticket (null: refused) and the ticket it displaced (or null). */
    record Entry(Ticket ticket, Ticket displaced) {
    }

    synchronized Entry enter(InetAddress address, Channel channel) {
        Ticket displaced = null;
        if (used >= slots) {
            displaced = victimFor(address);
            if (displaced == null) {
                return new Entry(null, null);
            }
            release(displaced);
        }
        Ticket t = new Ticket(address, channel);
        used++;
        unwelcomed.add(t);
        unwelcomedByAddress.merge(address, 1, Integer::sum);
        return new Entry(t, displaced);
    }

    private Ticket victimFor(InetAddress newcomer) {
        int most = 0;
        for (int n : unwelcomedByAddress.values()) {
            most = Math.max(most, n);
        }
        if (most <= unwelcomedByAddress.getOrDefault(newcomer, 0)) {
            return null;
        }
        Ticket oldestHeard = null;
        for (Ticket t : unwelcomed) {
            if (unwelcomedByAddress.get(t.address) == most) {
                if (!t.heard) {
                    return t;
                }
                if (oldestHeard == null) {
                    oldestHeard = t;
                }
            }
        }
        return oldestHeard;
    }

    /** The connection finished its hello: it keeps its slot for good. */
    synchronized void welcomed(Ticket t) {
        if (!t.released && !t.welcomed) {
            t.welcomed = true;
            forget(t);
        }
    }

    /** The connection ended (or was displaced): its slot is free. Idempotent. */
    synchronized void release(Ticket t) {
        if (t.released) {
            return;
        }
        t.released = true;
        used--;
        if (!t.welcomed) {
            forget(t);
        }
    }

    private void forget(Ticket t) {
        if (unwelcomed.remove(t)) {
            unwelcomedByAddress.computeIfPresent(t.address, (a, n) -> n == 1 ? null : n - 1);
        }
    }

    synchronized int used() {
        return used;
    }

    /** Slots held by connections that have not finished their hello; for tests. */
    synchronized int unwelcomed() {
        return unwelcomed.size();
    }
}
