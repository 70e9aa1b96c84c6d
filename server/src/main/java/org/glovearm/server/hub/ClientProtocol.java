// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.function.LongSupplier;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.ServerMessage;

/**
 * What every transport does with a client's lines, in one place: the hello first, then decoded
 * lines to the {@link Hub}, bad lines answered, and the handshake and idle deadlines counted on
 * complete lines, so a peer that trickles bytes without finishing a line is cut off like a
 * silent one. Fed by one thread per connection (a reader thread, or the selector loop); only
 * {@link #checkDeadline} may also run on another thread (the TLS transport's sweep).
 */
public final class ClientProtocol implements LineFramer.Sink {
    private final Hub hub;
    private final Outbox outbox;
    private final Peer peer;
    private final BooleanSupplier closing;
    private final HubConfig config;
    private final LongSupplier nanoClock;
    private volatile Session session;
    /** Volatile: the reader writes it, a transport's sweep on another thread may read it. */
    private volatile long lastLineNanos;

    /** @param closing true once the transport is closing this client: further input is ignored */
    public ClientProtocol(Hub hub, Outbox outbox, Peer peer, BooleanSupplier closing, HubConfig config) {
        this.hub = hub;
        this.outbox = outbox;
        this.peer = peer;
        this.closing = closing;
        this.config = config;
        this.nanoClock = config.nanoClock();
        this.lastLineNanos = nanoClock.getAsLong();
    }

    /** The admitted session, or null before the welcome. */
    public Session session() {
        return session;
    }

    @Override
    public void onLine(String line) {
        lastLineNanos = nanoClock.getAsLong();
        if (closing.getAsBoolean()) {
            return;
        }
        ClientMessage message;
        try {
            message = NetCodec.parseClient(line);
        } catch (NetProtocolException e) {
            bad(e.error(), e.getMessage());
            return;
        }
        if (session != null) {
            hub.handle(session, message);
        } else if (message instanceof ClientMessage.Hello) {
            admit((ClientMessage.Hello) message);
        } else {
            kick(NetError.HANDSHAKE_REQUIRED, "first line must be 'hello v=" + NetCodec.VERSION + " role=R name=N token=T'");
        }
    }

    @Override
    public void onOverflow(long droppedBytes) {
        lastLineNanos = nanoClock.getAsLong();
        if (!closing.getAsBoolean()) {
            bad(NetError.LINE_TOO_LONG, droppedBytes + " bytes, at most " + NetCodec.MAX_CLIENT_LINE_BYTES);
        }
    }

    /** True when no complete line came within the deadline that applies now (handshake or idle). */
    public boolean isLate() {
        long limitMs = session == null ? config.handshakeTimeoutMs() : config.idleTimeoutMs();
        return nanoClock.getAsLong() - lastLineNanos > TimeUnit.MILLISECONDS.toNanos(limitMs);
    }

    /**
     * Kicks the client when no complete line came within its deadline; true if it did. Safe to
     * call from the reader and from a transport's sweep thread: at worst both kick, and a second
     * kick of a closing peer adds nothing.
     */
    public boolean checkDeadline() {
        if (closing.getAsBoolean()) {
            return false;
        }
        long limitMs = session == null ? config.handshakeTimeoutMs() : config.idleTimeoutMs();
        if (nanoClock.getAsLong() - lastLineNanos <= TimeUnit.MILLISECONDS.toNanos(limitMs)) {
            return false;
        }
        kick(session == null ? NetError.HANDSHAKE_REQUIRED : NetError.IDLE_TIMEOUT, "no complete line for " + limitMs + " ms");
        return true;
    }

    /** Tells the hub the connection is gone; the transport calls it once, when the link ends. */
    public void ended() {
        if (session != null) {
            hub.leave(session);
        }
    }

    private void admit(ClientMessage.Hello hello) {
        try {
            session = hub.admit(hello, outbox, peer);
        } catch (NetProtocolException e) {
            kick(e.error(), e.getMessage());
        }
    }

    /**
     * Before the welcome a bad line ends the connection; after it the hub answers and counts it.
     * Transports call it too, for input refused before it became a line (a binary WebSocket message).
     */
    public void bad(NetError error, String detail) {
        if (session == null) {
            kick(error, detail);
        } else {
            hub.badLine(session, error, detail);
        }
    }

    private void kick(NetError error, String detail) {
        if (session == null) {
            hub.refused(peer, error, detail);
        }
        peer.closeAfter(new ServerMessage.Error(error, detail).line() + "\n");
    }
}
