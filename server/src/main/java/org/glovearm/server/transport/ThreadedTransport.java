// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

import java.io.IOException;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.SSLSocketFactory;
import org.glovearm.server.hub.Hub;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Blocking sockets, used for TLS: the thread {@code glovearm-accept} accepts plain TCP and, under
 * the cap, layers the JDK's TLS over it (the handshake then runs on the connection's own reader
 * thread, bounded by the handshake deadline), each served by a {@link Connection}. Over the cap
 * the plain socket is closed at once, with no TLS work on the accept thread.
 */
public final class ThreadedTransport implements Transport {
    private static final Logger LOG = LoggerFactory.getLogger(ThreadedTransport.class);
    static final long SWEEP_MS = 100;

    private final ServerSocket listener;
    private final SSLSocketFactory tls;
    private final Hub hub;
    private final TransportConfig config;
    private final ScheduledExecutorService timer;
    private final Set<Connection> connections = ConcurrentHashMap.newKeySet();
    private final AtomicInteger open = new AtomicInteger();
    private final AtomicLong nextId = new AtomicLong();
    private final AtomicLong refused = new AtomicLong();
    private final Thread acceptor;
    private final ScheduledFuture<?> sweeper;
    private volatile boolean closing;

    public ThreadedTransport(ServerSocket listener, SSLContext tls, Hub hub, TransportConfig config,
            ScheduledExecutorService timer) {
        this.listener = listener;
        this.tls = tls.getSocketFactory();
        this.hub = hub;
        this.config = config;
        this.timer = timer;
        this.sweeper = timer.scheduleWithFixedDelay(this::sweep, SWEEP_MS, SWEEP_MS, TimeUnit.MILLISECONDS);
        this.acceptor = new Thread(this::acceptLoop, "glovearm-accept");
        acceptor.start();
    }

    /** Kicks every connection past its handshake or idle deadline, whatever its reader is doing. */
    private void sweep() {
        for (Connection c : connections) {
            try {
                c.sweep();
            } catch (RuntimeException e) {
                // One connection's failure must not end the sweep, which the timer would then never rerun.
                LOG.warn("deadline sweep of a connection failed", e);
            }
        }
    }

    @Override
    public int port() {
        return listener.getLocalPort();
    }

    @Override
    public int openConnections() {
        return open.get();
    }

    @Override
    public long refusedConnections() {
        return refused.get();
    }

    private void acceptLoop() {
        while (!closing) {
            try {
                admit(listener.accept());
            } catch (IOException e) {
                if (!closing) {
                    LOG.warn("accept failed: {}", e.toString());
                }
            }
        }
    }

    private void admit(Socket plain) {
        if (open.incrementAndGet() > config.maxConnections()) {
            open.decrementAndGet();
            refused.incrementAndGet();
            closeQuietly(plain);
            return;
        }
        SSLSocket socket;
        try {
            plain.setTcpNoDelay(true);
            socket = (SSLSocket) tls.createSocket(plain, null, plain.getPort(), true);
            socket.setUseClientMode(false);
        } catch (IOException e) {
            closeQuietly(plain);
            open.decrementAndGet();
            return;
        }
        Connection[] self = new Connection[1];
        self[0] = new Connection(socket, nextId.incrementAndGet(), hub, config, timer, () -> {
            connections.remove(self[0]);
            open.decrementAndGet();
        });
        connections.add(self[0]);
        self[0].start();
    }

    @Override
    public void close() {
        closing = true;
        sweeper.cancel(false);
        closeQuietly(listener);
        for (Connection c : connections) {
            c.closeAfter(null);
        }
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs());
        while (open.get() > 0 && System.nanoTime() < deadline) {
            try {
                Thread.sleep(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
        for (Connection c : connections) {
            c.closeNow();
        }
        try {
            acceptor.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static void closeQuietly(AutoCloseable c) {
        try {
            c.close();
        } catch (Exception ignored) {
            // Nothing useful to do when closing an already broken socket fails.
        }
    }
}
