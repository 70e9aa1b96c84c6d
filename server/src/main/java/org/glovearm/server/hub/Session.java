// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.LongAdder;
import org.HdrHistogram.Histogram;
import org.HdrHistogram.SynchronizedHistogram;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/** One admitted client: its name and role, what it follows, its outbox and counters. */
public final class Session {
    private static final long MAX_LATENCY_US = TimeUnit.MINUTES.toMicros(10);

    final String name;
    final Role role;
    public final Outbox outbox;
    final Peer peer;
    final StrikeBucket strikes;
    /** This arm's slot in an observer's outbox for {@code arm NAME FROM (x,y,z)}; a space never occurs in a name. */
    final String commandKey;
    private volatile String follow;
    private final LongAdder in = new LongAdder();
    private final LongAdder out = new LongAdder();
    /** True while a {@code recordings} listing for this client is being read. */
    private final AtomicBoolean listing = new AtomicBoolean();
    private final Histogram latencyUs = new SynchronizedHistogram(MAX_LATENCY_US, 2);

    Session(String name, Role role, String follow, Outbox outbox, Peer peer, StrikeBucket strikes) {
        this.name = name;
        this.role = role;
        this.follow = follow;
        this.outbox = outbox;
        this.peer = peer;
        this.strikes = strikes;
        this.commandKey = "arm " + name;
    }

    /** An arm's slot in an observer's outbox for its {@code arm NAME stopped|running} line. */
    static String stateKey(String arm) {
        return "state " + arm;
    }

    String follow() {
        return follow;
    }

    void follow(String source) {
        this.follow = source;
    }

    /** Claims the one listing this client may have in progress; false when one already is. */
    boolean startListing() {
        return listing.compareAndSet(false, true);
    }

    void endListing() {
        listing.set(false);
    }

    void countIn() {
        in.increment();
    }

    /** Called by the writer for every stream line written, with the time it waited in the server. */
    public void countOut(long latencyNanos) {
        out.increment();
        latencyUs.recordValue(Math.min(MAX_LATENCY_US, Math.max(0, latencyNanos / 1000)));
    }

    /** Queues a reply; a client whose reply queue overflows does not read and is disconnected. */
    void reply(ServerMessage message) {
        replyText(message.line());
    }

    /** Queues reply text of one or more lines (a list block), without its final LF. */
    void replyText(String text) {
        if (!outbox.offerReply(text + "\n")) {
            kick(NetError.TOO_SLOW, "reply queue full");
        }
    }

    /** Queues a list reply ({@code status}, {@code recordings}); see {@link Outbox#listIsNewestReply}. */
    void replyList(String kind, String text) {
        if (!outbox.offerList(kind, text + "\n")) {
            kick(NetError.TOO_SLOW, "reply queue full");
        }
    }

    void kick(NetError error, String detail) {
        peer.closeAfter(new ServerMessage.Error(error, detail).line() + "\n");
    }

    public ClientStatus status() {
        String f = follow;
        return new ClientStatus(name, role, f == null ? "-" : f, in.sum(), out.sum(), outbox.drops(),
                latencyUs.getValueAtPercentile(50), latencyUs.getValueAtPercentile(99), latencyUs.getMaxValue(),
                outbox.held());
    }
}
