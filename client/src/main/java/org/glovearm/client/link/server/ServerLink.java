package org.glovearm.client.link.server;

import java.io.IOException;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LatestValue;
import org.glovearm.client.link.LinkStats;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/**
 * The glove client's link to the server: connects as a {@code source} and publishes every
 * command. {@link #submit} only stores the newest command (latest value wins) and returns; the
 * thread {@code server-link-NAME} sends it, pings within the server's idle limit, and reconnects
 * with back-off, re-sending the last command after a reconnect so arms catch up at once. The
 * thread {@code server-link-NAME-read} reads replies: {@code error:N} lines count as rejected,
 * and a server silent for two ping periods counts as gone (half-open connection).
 * The server does not acknowledge stream lines, so {@code acknowledged} stays 0.
 *
 * <p>A source drives no arm of its own, so {@link #stop} and {@link #resume} change nothing here:
 * the glove keeps publishing. Arms are stopped one by one at the server (a controller's
 * {@code stop ARM}), which stops routing to them and tells each arm client to halt its board;
 * the glove's stream going on is what lets a resumed arm catch up at once.
 */
public final class ServerLink implements ArmLink {
    /** How often the sender wakes to notice a connection the reader saw end. */
    private static final long POLL_MS = 100;

    private final Reconnector reconnector;
    private final int reconnectorTimeoutMs;
    private final LatestValue<ArmCommand> pending = new LatestValue<>();
    private volatile ArmCommand lastSent;
    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong sent = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong superseded = new AtomicLong();

    public ServerLink(ServerEndpoint endpoint, ClientTiming timing) {
        this.reconnector = new Reconnector(endpoint, Role.SOURCE, null, timing);
        this.reconnectorTimeoutMs = timing.connectTimeoutMs();
        reconnector.start("server-link-" + endpoint.name(), this::serve);
    }

    /** Connects to {@code host:port} as source {@code name} with the source token. */
    public static ServerLink connect(String host, int port, String name, String token) {
        return new ServerLink(ServerEndpoint.plain(host, port, name, token), ClientTiming.DEFAULT);
    }

    @Override
    public void submit(ArmCommand command) {
        submitted.incrementAndGet();
        if (pending.put(command)) {
            superseded.incrementAndGet();
        }
    }

    /** Idle once the newest command has been written to the server (it sends no replies to them). */
    @Override
    public boolean isIdle() {
        return pending.isEmpty();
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

    /** True while a greeted connection is up. */
    public boolean isConnected() {
        return reconnector.isConnected();
    }

    @Override
    public void close() {
        reconnector.close();
    }

    private void serve(ServerConnection c) throws IOException {
        Thread reader = new Thread(() -> readReplies(c), reconnector.threadName() + "-read");
        reader.setDaemon(true);
        reader.start();
        ArmCommand resend = lastSent;
        if (resend != null) {
            write(c, resend);
        }
        long lastPingNanos = System.nanoTime();
        long keepAliveNanos = c.keepAliveMs() * 1_000_000;
        while (reader.isAlive() && !reconnector.closed()) {
            ArmCommand next;
            try {
                next = pending.take(POLL_MS);
            } catch (InterruptedException e) {
                return;
            }
            if (next != null) {
                write(c, next);
            }
            // Pinged even while streaming: the pongs are what tells the reader the server lives.
            if (System.nanoTime() - lastPingNanos > keepAliveNanos) {
                c.send("ping");
                lastPingNanos = System.nanoTime();
            }
        }
    }

    /** Remembers the command first: if the write fails it is the one re-sent after reconnecting. */
    private void write(ServerConnection c, ArmCommand command) throws IOException {
        lastSent = command;
        c.send(ArmCommandCodec.format(command));
        sent.incrementAndGet();
    }

    private void readReplies(ServerConnection c) {
        try {
            c.setReadTimeoutMs((int) Math.min(Integer.MAX_VALUE, 2 * c.keepAliveMs() + reconnectorTimeoutMs));
            for (ServerMessage m = c.read(); m != null; m = c.read()) {
                if (m instanceof ServerMessage.Error) {
                    rejected.incrementAndGet();
                }
            }
        } catch (IOException ended) {
            // The connection broke: the sender notices the reader ended and reconnects.
        } finally {
            c.close();
        }
    }
}
