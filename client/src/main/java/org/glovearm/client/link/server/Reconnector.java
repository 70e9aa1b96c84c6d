// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;
import java.net.ConnectException;
import java.net.SocketTimeoutException;
import java.net.UnknownHostException;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.base.ReconnectLoop;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A server client's session in the shared {@link ReconnectLoop}, for {@link ServerLink} and
 * {@link ServerFeed}: opens a greeted connection, hands it to the session body until it ends, and
 * words why it ended; the loop then waits a back-off that doubles from {@code minBackoffMs} to
 * {@code maxBackoffMs} and resets after a good session, one that lasted {@code maxBackoffMs}
 * ({@link Backoff}). Time is the injected {@link Clock}'s.
 */
final class Reconnector {
    /** Serves one greeted connection until it ends; returns normally or by an I/O error. */
    interface Body {
        void serve(ServerConnection connection) throws IOException;
    }

    private static final Logger LOG = LoggerFactory.getLogger(Reconnector.class);

    private final ServerEndpoint endpoint;
    private final Role role;
    private final ClientTiming timing;
    private final AtomicLong sessions = new AtomicLong();
    private final AtomicLong timeouts = new AtomicLong();
    private volatile ServerConnection current;
    private volatile boolean closed;
    private volatile String follow;
    private final ReconnectLoop loop;
    private Thread thread;

    Reconnector(ServerEndpoint endpoint, Role role, String follow, ClientTiming timing, Clock clock) {
        this.endpoint = endpoint;
        this.role = role;
        this.follow = follow;
        this.timing = timing;
        // One line when the server goes away and one per new reason, never one per attempt.
        this.loop = new ReconnectLoop(clock, new Backoff(timing.minBackoffMs(), timing.maxBackoffMs()),
                new ReconnectLoop.Log() {
                    @Override
                    public void down(String why, long delayMs, long maxDelayMs) {
                        LOG.warn("server {}: {}; retrying in {} ms, then at most {} ms apart, until it is back",
                                endpoint, why, delayMs, maxDelayMs);
                    }

                    @Override
                    public void retrying(String why, long delayMs) {
                        LOG.debug("server {}: {}; retrying in {} ms", endpoint, why, delayMs);
                    }
                });
    }

    /** Starts the client's own named daemon thread, which runs {@code body} until {@link #close}. */
    void start(String threadName, Body body) {
        thread = new Thread(() -> run(body), threadName);
        thread.setDaemon(true);
        thread.start();
    }

    /** The name of the client's thread, for the threads it starts beside it. */
    String threadName() {
        return thread.getName();
    }

    private void run(Body body) {
        long[] replacedMs = {-1};
        loop.run(connected -> {
            long servedFromMs = -1;
            try (ServerConnection c = ServerConnection.open(endpoint, role, follow, timing.connectTimeoutMs())) {
                current = c;
                sessions.incrementAndGet();
                connected.run();
                servedFromMs = loop.nowMs();
                logConnected(loop.retry().recovered(servedFromMs));
                body.serve(c);
                return "connection lost";
            } catch (Replaced e) {
                long nowMs = loop.nowMs();
                if (replacedMs[0] >= 0 && nowMs - replacedMs[0] < replacedAgainWithinMs()) {
                    LOG.error("server {}: {} again: another client runs as {} under the name {}; not reconnecting,"
                            + " or the two would take turns throwing each other off: give each client its own name"
                            + " (--name; follow.name for follow, server.name for run), then restart this one",
                            endpoint, e.getMessage(), role.wireName(), endpoint.name());
                    return null;
                }
                replacedMs[0] = nowMs;
                return "connection lost: " + e.getMessage() + " (another client took this name, e.g. doctor's"
                        + " check; should it happen again soon, this one stays off)";
            } catch (SocketTimeoutException e) {
                timeouts.incrementAndGet();
                return servedFromMs >= 0 ? describe(true, e, endpoint)
                        : "cannot connect: no answer within " + timing.connectTimeoutMs() + " ms";
            } catch (IOException e) {
                return describe(servedFromMs >= 0, e, endpoint);
            } catch (NetProtocolException e) {
                return e.getMessage() + advice(e.error(), role);
            } catch (RuntimeException e) {
                // A bug in the session body (or a listener it calls) must not end the link for good.
                LOG.error("{}: the session failed; reconnecting", endpoint, e);
                return "the session failed: " + e;
            } finally {
                current = null;
            }
        }, () -> closed);
    }

    /**
     * How soon a second replacement shows two clients taking turns: within one round of it, each
     * one's back-off (at most the longest) and connection. Later, it is a new story (a second
     * doctor check a while after the first).
     */
    private long replacedAgainWithinMs() {
        return 2 * timing.maxBackoffMs() + timing.connectTimeoutMs();
    }

    /** Why a session ended or an attempt failed, in words for the log. */
    private static String describe(boolean wasConnected, IOException e, ServerEndpoint endpoint) {
        return (wasConnected ? "connection lost: " : "cannot connect: ") + failure(e, endpoint);
    }

    private void logConnected(long downMs) {
        if (downMs < 0) {
            LOG.info("server {}: connected as {}", endpoint, role.wireName());
        } else {
            LOG.info("server {}: connected again as {}, {} ms after it went away", endpoint, role.wireName(), downMs);
        }
    }

    /** A connection failure in plain words, with what to check. */
    static String failure(IOException e, ServerEndpoint endpoint) {
        if (e instanceof ConnectException) {
            return "nothing listens on " + endpoint.host() + ":" + endpoint.port()
                    + " (is glovearm-server running there, and does a firewall let the port through?)";
        }
        if (e instanceof UnknownHostException) {
            return "unknown host " + endpoint.host() + " (check server.host)";
        }
        return e.getMessage() == null ? e.toString() : e.getMessage();
    }

    /** What to change when the server refused the hello. */
    static String advice(NetError error, Role role) {
        return switch (error) {
            case AUTH_FAILED -> " (set server.token, or --token, to the " + role.wireName()
                    + "= line of the server's tokens.properties)";
            case NAME_IN_USE -> " (another client runs under this name: stop it, or choose another with --name)";
            case UNSUPPORTED_VERSION -> " (update the client or the server so that both speak the same version)";
            default -> "";
        };
    }

    /** The source to follow on the next (re)connection. */
    void follow(String source) {
        this.follow = source;
    }

    boolean isConnected() {
        return current != null;
    }

    ServerConnection current() {
        return current;
    }

    boolean closed() {
        return closed;
    }

    /** True once the loop ended by itself, not closed: it stays off for good (a name taken twice). */
    boolean gaveUp() {
        return !closed && thread != null && !thread.isAlive();
    }

    /** Sessions after the first one. */
    long reconnects() {
        return Math.max(0, sessions.get() - 1);
    }

    long timeouts() {
        return timeouts.get();
    }

    /** Ends the loop: closes the current connection and waits (2 s at most) for the thread. */
    void close() {
        closed = true;
        ServerConnection c = current;
        if (c != null) {
            c.close();
        }
        thread.interrupt();
        try {
            thread.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
