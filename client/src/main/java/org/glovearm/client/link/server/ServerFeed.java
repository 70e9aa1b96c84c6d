// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;
import java.net.SocketTimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.ArmLink;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Receives routed commands from the server: as an {@code arm} that follows one source and hands
 * every command to its {@link ArmLink} (the Pi beside the arm), or as an {@code observer} that
 * sees every source. One thread, {@code server-feed-NAME}, reads; it pings when the server has
 * been quiet for a ping period, treats three silent periods as a lost server, and reconnects with
 * back-off. The listener runs on that thread and must not block: an {@link ArmLink#submit}
 * returns at once by contract.
 *
 * <p>As an arm, the server's {@code stop} and {@code resume} lines become {@link ArmLink#stop} and
 * {@link ArmLink#resume}, so a controller's Stop halts the board itself, ahead of any command still
 * queued on the serial line.
 */
public final class ServerFeed implements AutoCloseable {
    /** Called for every routed command: who sent it (source, controller or recording) and what. */
    public interface Listener {
        void onCommand(String from, ArmCommand command);

        /** The server says a controller stopped ({@code true}) or resumed this arm. */
        default void onHalt(boolean stopped) {
        }
    }

    private static final Logger LOG = LoggerFactory.getLogger(ServerFeed.class);

    private final Reconnector reconnector;
    private final Clock clock;
    private final Listener listener;
    private final AtomicLong received = new AtomicLong();
    private final AtomicLong errors = new AtomicLong();

    private ServerFeed(ServerEndpoint endpoint, Role role, String follow, Listener listener, ClientTiming timing,
            Clock clock) {
        this.clock = clock;
        this.reconnector = new Reconnector(endpoint, role, follow, timing, clock);
        this.listener = listener;
        reconnector.start("server-feed-" + endpoint.name(), this::serve);
    }

    /** Connects as arm {@code endpoint.name()} following {@code source}; commands go to {@code arm}. */
    public static ServerFeed arm(ServerEndpoint endpoint, String source, ArmLink arm, ClientTiming timing) {
        return arm(endpoint, source, arm, timing, Clock.SYSTEM);
    }

    /** As above, on {@code clock}: the back-off's waits and the ping period are its time. */
    public static ServerFeed arm(ServerEndpoint endpoint, String source, ArmLink arm, ClientTiming timing,
            Clock clock) {
        return new ServerFeed(endpoint, Role.ARM, source, new Listener() {
            @Override
            public void onCommand(String from, ArmCommand command) {
                arm.submit(command);
            }

            @Override
            public void onHalt(boolean stopped) {
                if (stopped) {
                    arm.stop();
                } else {
                    arm.resume();
                }
            }
        }, timing, clock);
    }

    /** Connects as an observer; every source's commands go to {@code listener}. */
    public static ServerFeed observer(ServerEndpoint endpoint, Listener listener, ClientTiming timing) {
        return new ServerFeed(endpoint, Role.OBSERVER, null, listener, timing, Clock.SYSTEM);
    }

    /** An arm switches to another source now (if connected) and after every reconnect. */
    public void follow(String source) throws IOException {
        reconnector.follow(source);
        ServerConnection c = reconnector.current();
        if (c != null) {
            c.send(new ClientMessage.Follow(source).line());
        }
    }

    public boolean isConnected() {
        return reconnector.isConnected();
    }

    /** Commands handed to the listener since the feed was created. */
    public long received() {
        return received.get();
    }

    /** {@code error:N} lines the server sent. */
    public long errors() {
        return errors.get();
    }

    public long reconnects() {
        return reconnector.reconnects();
    }

    /** True once the feed stopped reconnecting for good (another client kept taking its name). */
    boolean gaveUp() {
        return reconnector.gaveUp();
    }

    @Override
    public void close() {
        reconnector.close();
    }

    private void serve(ServerConnection c) throws IOException {
        int periodMs = (int) Math.min(Integer.MAX_VALUE, c.keepAliveMs());
        c.setReadTimeoutMs(periodMs);
        long lastPingNanos = clock.nowNs();
        int silentPeriods = 0;
        while (!reconnector.closed()) {
            ServerMessage m = null;
            try {
                m = c.read();
                if (m == null) {
                    return;
                }
                silentPeriods = 0;
            } catch (SocketTimeoutException quiet) {
                if (++silentPeriods > 2) {
                    throw new IOException("server silent for " + 3L * periodMs + " ms"); // half-open
                }
            }
            // The server counts only our lines as signs of life, so ping even while commands flow.
            if (clock.nowNs() - lastPingNanos > periodMs * 1_000_000L) {
                c.send("ping");
                lastPingNanos = clock.nowNs();
            }
            if (m != null) {
                dispatch(m);
            }
        }
    }

    private void dispatch(ServerMessage m) throws Replaced {
        if (m instanceof ServerMessage.Deliver) {
            ServerMessage.Deliver d = (ServerMessage.Deliver) m;
            received.incrementAndGet();
            listener.onCommand(d.from(), d.command());
        } else if (m instanceof ServerMessage.Halt) {
            boolean stopped = ((ServerMessage.Halt) m).stopped();
            LOG.info("server: {}", stopped ? "stop" : "resume");
            listener.onHalt(stopped);
        } else if (m instanceof ServerMessage.Error e) {
            errors.incrementAndGet();
            if (e.error() == NetError.NAME_IN_USE) {
                throw new Replaced(e.line());
            }
            LOG.warn("server: {}", m.line());
        }
    }
}
