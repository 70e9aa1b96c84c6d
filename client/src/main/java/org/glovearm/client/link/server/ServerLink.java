// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;
import java.net.SocketTimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LatestValue;
import org.glovearm.client.link.LinkStats;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/**
 * The glove client's link to the server: connects as a {@code source} and publishes every
 * command, latest value wins.
 *
 * <p>On plain TCP, {@link #submit} writes the command on the caller's (capture) thread: when
 * connected and no partial line is pending, the bytes are handed to the kernel before it returns,
 * with no thread wake-up in between ({@link ChannelConnection#trySend}, which never blocks).
 * Otherwise (not connected, the rest of a line still pending, the kernel's buffer full because
 * the server stopped reading, or TLS) the command waits in a one-slot mailbox and the thread
 * {@code server-link-NAME} sends it; a newer command replaces a waiting one (counted as
 * superseded), so a stalled server costs one command and one partial line of memory at most.
 * Every command carries a sequence number, and no thread writes a command older than one already
 * written, so the server always ends with the newest.
 *
 * <p>The thread {@code server-link-NAME} also finishes partial lines, pings within the server's
 * idle limit, and reconnects with back-off, re-sending the last command after a reconnect so arms
 * catch up at once. The thread {@code server-link-NAME-read} reads replies: {@code error:N} lines
 * count as rejected, and a server silent for two ping periods counts as gone (half-open
 * connection). The server does not acknowledge stream lines, so {@code acknowledged} stays 0.
 * Over TLS (a blocking socket) only {@code server-link-NAME} writes.
 *
 * <p>A source drives no arm of its own, so {@link #stop} and {@link #resume} change nothing here:
 * the glove keeps publishing. Arms are stopped one by one at the server (a controller's
 * {@code stop ARM}), which stops routing to them and tells each arm client to halt its board;
 * the glove's stream going on is what lets a resumed arm catch up at once.
 */
public final class ServerLink implements ArmLink {
    /** How often the sender wakes to notice a connection the reader saw end. */
    private static final long POLL_MS = 100;

    /** A command waiting for the link's thread, numbered in submit order. */
    private record Pending(ArmCommand command, long seq) {
    }

    private final Reconnector reconnector;
    private final Clock clock;
    private final int reconnectorTimeoutMs;
    private final LatestValue<Pending> pending = new LatestValue<>();
    /** Orders numbering, writing and parking of commands; held only around non-blocking steps. */
    private final Object sendLock = new Object();
    private long lastSeq;    // guarded by sendLock
    private long writtenSeq; // guarded by sendLock: the newest command handed to a connection
    private ArmCommand lastSent; // guarded by sendLock
    /** The connection commands go to, once the link's thread has set it up (null while down). */
    private volatile ServerConnection ready;
    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong superseded = new AtomicLong();

    public ServerLink(ServerEndpoint endpoint, ClientTiming timing) {
        this(endpoint, timing, Clock.SYSTEM);
    }

    /** As above, on {@code clock}: the back-off's waits and the ping period are its time. */
    public ServerLink(ServerEndpoint endpoint, ClientTiming timing, Clock clock) {
        this.clock = clock;
        this.reconnector = new Reconnector(endpoint, Role.SOURCE, null, timing, clock);
        this.reconnectorTimeoutMs = timing.connectTimeoutMs();
        reconnector.start("server-link-" + endpoint.name(), this::serve);
    }

    /** Connects to {@code host:port} as source {@code name} with the source token. */
    public static ServerLink connect(String host, int port, String name, String token) {
        return new ServerLink(ServerEndpoint.plain(host, port, name, token), ClientTiming.DEFAULT);
    }

    /** Writes at once when it can (see the class comment), else leaves it to the link's thread. */
    @Override
    public void submit(ArmCommand command) {
        submitted.incrementAndGet();
        ServerConnection c = ready;
        synchronized (sendLock) {
            long seq = ++lastSeq;
            if (c != null && c.canTrySend() && writeNow(c, command, seq)) {
                if (pending.clear()) {
                    superseded.incrementAndGet();
                }
                return;
            }
            if (pending.put(new Pending(command, seq))) {
                superseded.incrementAndGet();
            }
        }
    }

    /** On the caller's thread: a broken connection is closed for the link's thread to replace. */
    private boolean writeNow(ServerConnection c, ArmCommand command, long seq) {
        try {
            return tryWrite(c, command, seq);
        } catch (IOException e) {
            c.close();
            return false;
        }
    }

    /** Under sendLock: hands the command to the kernel if it takes it now, and records it. */
    private boolean tryWrite(ServerConnection c, ArmCommand command, long seq) throws IOException {
        if (!c.trySend(ArmCommandCodec.format(command))) {
            return false;
        }
        recordWrite(command, seq);
        return true;
    }

    private void recordWrite(ArmCommand command, long seq) {
        writtenSeq = seq;
        lastSent = command;
        sent.incrementAndGet();
    }

    /**
     * Idle once the newest command has been handed to the kernel whole (the server sends no
     * replies to them). Judged by sequence numbers, not by the mailbox being empty: the link's
     * thread holds a command it took from the mailbox until it is written, over TLS for a whole
     * blocking write, and the mailbox is empty meanwhile.
     */
    @Override
    public boolean isIdle() {
        synchronized (sendLock) {
            if (writtenSeq != lastSeq) {
                return false;
            }
        }
        ServerConnection c = ready;
        return c == null || c.backlogBytes() == 0;
    }

    @Override
    public LinkStats stats() {
        return new LinkStats(submitted.get(), sent.get(), 0, rejected.get(), superseded.get(),
                reconnector.timeouts(), reconnector.reconnects());
    }

    /** Publishing goes on: see the class comment. */
    @Override
    public void stop() {
    }

    /** Publishing never paused: see the class comment. */
    @Override
    public void resume() {
    }

    /** True while a greeted connection is up and commands go to it. */
    public boolean isConnected() {
        return ready != null;
    }

    /** True once the link stopped reconnecting for good (another client kept taking its name). */
    boolean gaveUp() {
        return reconnector.gaveUp();
    }

    /** Bytes this link holds beyond the kernel's buffer: the rest of one partial line at most. */
    int backlogBytes() {
        ServerConnection c = ready;
        return c == null ? 0 : c.backlogBytes();
    }

    @Override
    public void close() {
        reconnector.close();
    }

    /**
     * Serves one connection until its reader ends; the reader's reason for ending (the server
     * closed, went silent, or the read failed) becomes the session's, so the log names it rather
     * than the closed channel the sender then trips over.
     */
    private void serve(ServerConnection c) throws IOException {
        AtomicReference<IOException> ended = new AtomicReference<>();
        Thread reader = new Thread(() -> readReplies(c, ended), reconnector.threadName() + "-read");
        reader.setDaemon(true);
        reader.start();
        queueResend();
        ready = c;
        try {
            sendUntilEnd(c, reader);
        } catch (IOException e) {
            IOException why = ended.get();
            if (why == null) {
                throw e;
            }
            why.addSuppressed(e);
            throw why;
        } finally {
            ready = null;
        }
        if (ended.get() != null) {
            throw ended.get();
        }
    }

    /** The last command written goes out first on a new connection, unless a newer one waits. */
    private void queueResend() {
        synchronized (sendLock) {
            if (lastSent != null && pending.putIfEmpty(new Pending(lastSent, lastSeq + 1))) {
                lastSeq++;
            }
        }
    }

    private void sendUntilEnd(ServerConnection c, Thread reader) throws IOException {
        long lastPingNanos = clock.nowNs();
        long keepAliveNanos = c.keepAliveMs() * 1_000_000;
        while (reader.isAlive() && !reconnector.closed()) {
            if (!c.flushBacklog()) {
                c.awaitWritable(POLL_MS);
                continue;
            }
            Pending next;
            try {
                next = pending.take(POLL_MS);
            } catch (InterruptedException e) {
                return;
            }
            if (next != null && !write(c, next)) {
                c.awaitWritable(POLL_MS);
            }
            // Pinged even while streaming: the pongs are what tells the reader the server lives.
            if (clock.nowNs() - lastPingNanos > keepAliveNanos && ping(c)) {
                lastPingNanos = clock.nowNs();
            }
        }
    }

    /**
     * On the link's thread: writes a command taken from the mailbox; false when the kernel took
     * nothing. A command not written waits in the mailbox again unless a newer one came, also
     * when the write failed, so the next connection sends it. Over TLS this thread is the only
     * writer and may block, so it writes outside the lock.
     */
    private boolean write(ServerConnection c, Pending p) throws IOException {
        if (!c.canTrySend()) {
            try {
                c.send(ArmCommandCodec.format(p.command()));
            } catch (IOException e) {
                park(p);
                throw e;
            }
            synchronized (sendLock) {
                recordWrite(p.command(), p.seq());
            }
            return true;
        }
        synchronized (sendLock) {
            if (p.seq() <= writtenSeq) { // the capture thread wrote a newer one meanwhile
                superseded.incrementAndGet();
                return true;
            }
            try {
                if (tryWrite(c, p.command(), p.seq())) {
                    return true;
                }
            } catch (IOException e) {
                park(p);
                throw e;
            }
            park(p);
            return false;
        }
    }

    /** Puts an unwritten command back in the mailbox, unless a newer one waits there. */
    private void park(Pending p) {
        synchronized (sendLock) {
            if (!pending.putIfEmpty(p)) {
                superseded.incrementAndGet();
            }
        }
    }

    /** True once the ping was handed over; a full buffer skips it (the server reads nothing then). */
    private static boolean ping(ServerConnection c) throws IOException {
        if (!c.canTrySend()) {
            c.send("ping");
            return true;
        }
        return c.trySend("ping");
    }

    /** Reads until the connection ends, then says why in {@code ended} before closing it. */
    private void readReplies(ServerConnection c, AtomicReference<IOException> ended) {
        int silentMs = (int) Math.min(Integer.MAX_VALUE, 2 * c.keepAliveMs() + reconnectorTimeoutMs);
        try {
            c.setReadTimeoutMs(silentMs);
            String lastError = null; // the last line read, if it was an error
            for (ServerMessage m = c.read(); m != null; m = c.read()) {
                lastError = null;
                if (m instanceof ServerMessage.Error e) {
                    rejected.incrementAndGet();
                    if (e.error() == NetError.NAME_IN_USE) {
                        throw new Replaced(e.line());
                    }
                    lastError = e.line();
                }
            }
            // A server that closes says why in its last line (error:19 shutting down, error:21 a
            // full outbox, ...): the log names it, once per outage, instead of a bare "closed". An
            // error followed by other lines (a refused command long ago) is not the reason.
            ended.set(new IOException(lastError == null ? "the server closed the connection"
                    : "the server closed the connection after " + lastError));
        } catch (SocketTimeoutException e) {
            // half-open: no pong to our pings
            ended.set(new IOException("server silent for " + silentMs + " ms"));
        } catch (Replaced e) {
            ended.set(e);
        } catch (IOException e) {
            // The connection broke: the sender notices the reader ended and reconnects.
            ended.set(new IOException(e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName()));
        } finally {
            c.close();
        }
    }
}
