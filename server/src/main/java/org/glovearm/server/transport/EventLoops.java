package org.glovearm.server.transport;

import io.netty.channel.EventLoopGroup;
import io.netty.channel.nio.NioEventLoopGroup;
import io.netty.util.concurrent.DefaultThreadFactory;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;

/**
 * The server's event-loop threads ({@code glovearm-io-*}, one per core, at most four): every
 * connection of every listener (plain TCP, TLS, the web app) is served on one of them, so the
 * thread count does not grow with the number of clients. The listeners on them close together
 * with the server, sharing one grace period, before the threads stop.
 */
final class EventLoops {
    private final EventLoopGroup group;
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();

    EventLoops() {
        int threads = Math.max(1, Math.min(4, Runtime.getRuntime().availableProcessors()));
        this.group = new NioEventLoopGroup(threads, new DefaultThreadFactory("glovearm-io", false));
    }

    EventLoopGroup group() {
        return group;
    }

    void add(Listener listener) {
        listeners.add(listener);
    }

    /** A listener closed on its own (the web app stopped while the server runs). */
    void remove(Listener listener) {
        listeners.remove(listener);
    }

    /**
     * Stops accepting everywhere, lets every connection drain its last line within
     * {@code graceMs} (shared by all listeners), cuts the rest, then stops the threads.
     */
    void close(long graceMs) {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(graceMs);
        for (Listener l : listeners) {
            l.stopAccepting();
        }
        for (Listener l : listeners) {
            l.drainUntil(deadline);
        }
        group.shutdownGracefully(0, 1, TimeUnit.SECONDS).awaitUninterruptibly(5, TimeUnit.SECONDS);
    }
}
