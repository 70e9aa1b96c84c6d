package org.glovearm.server;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import javax.net.ssl.SSLServerSocket;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The multi-client server on plain Java SE sockets (optionally TLS). {@link #start} binds and
 * returns at once; an acceptor thread admits connections up to the cap, each served by a
 * {@link Connection}. The lead's end-to-end test and the demo call it in-process; {@link ServerMain}
 * runs it from the command line.
 */
public final class GloveServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(GloveServer.class);

    private final ServerConfig config;
    private final Tokens tokens;
    private final ServerSocket listener;
    private final Hub hub;
    private final Replayer replayer;
    private final ScheduledExecutorService timer;
    private final ScheduledExecutorService replayThread;
    private final Set<Connection> connections = ConcurrentHashMap.newKeySet();
    private final AtomicInteger open = new AtomicInteger();
    private final AtomicLong nextId = new AtomicLong();
    private final AtomicLong refused = new AtomicLong();
    private final Thread acceptor;
    private volatile boolean closing;

    private GloveServer(ServerConfig config, Tokens tokens, ServerSocket listener, Hub hub) {
        this.config = config;
        this.tokens = tokens;
        this.listener = listener;
        this.hub = hub;
        this.timer = Executors.newSingleThreadScheduledExecutor(r -> new Thread(r, "glovearm-timer"));
        this.replayThread = Executors.newSingleThreadScheduledExecutor(r -> new Thread(r, "glovearm-replay"));
        this.replayer = new Replayer(replayThread, config.nanoClock, hub::deliverToArm);
        hub.replayer(replayer);
        this.acceptor = new Thread(this::acceptLoop, "glovearm-accept");
    }

    /** Loads or creates the tokens, binds, and starts accepting. */
    public static GloveServer start(ServerConfig config) throws IOException {
        Tokens tokens = config.tokens != null ? config.tokens : TokenStore.loadOrCreate(config.dataDir, config.announce);
        RecordingStore recordings = new RecordingStore(config.dataDir);
        ServerSocket listener = bind(config);
        GloveServer server = new GloveServer(config, tokens, listener, new Hub(config, tokens, recordings));
        server.acceptor.start();
        LOG.info("glovearm server listening on {}{}", listener.getLocalSocketAddress(), config.tls != null ? " (TLS)" : "");
        return server;
    }

    private static ServerSocket bind(ServerConfig config) throws IOException {
        ServerSocket s = config.tls != null
                ? config.tls.serverContext().getServerSocketFactory().createServerSocket()
                : new ServerSocket();
        try {
            s.setReuseAddress(true);
            s.bind(new InetSocketAddress(config.bindAddress, config.port), 512);
            return s;
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot listen on " + config.bindAddress.getHostAddress() + ":" + config.port
                    + ": " + e.getMessage(), e);
        }
    }

    public int port() {
        return listener.getLocalPort();
    }

    /** The role tokens in force (from the config, or the data directory's token file). */
    public Tokens tokens() {
        return tokens;
    }

    public Path dataDir() {
        return config.dataDir;
    }

    /** The status table, as the {@code status} command lists it. */
    public List<ClientStatus> status() {
        return hub.status();
    }

    /** Connections open right now, admitted or not. */
    public int openConnections() {
        return open.get();
    }

    /** Connections refused because the cap was reached. */
    public long refusedConnections() {
        return refused.get();
    }

    /** Adds a listener to every source's stream (the MQTT bridge). */
    void addTap(Hub.StreamTap tap) {
        hub.addTap(tap);
    }

    Hub hub() {
        return hub;
    }

    private void acceptLoop() {
        while (!closing) {
            Socket socket;
            try {
                socket = listener.accept();
            } catch (IOException e) {
                if (!closing) {
                    LOG.warn("accept failed: {}", e.toString());
                }
                continue;
            }
            admitSocket(socket);
        }
    }

    private void admitSocket(Socket socket) {
        if (open.incrementAndGet() > config.maxConnections) {
            open.decrementAndGet();
            refused.incrementAndGet();
            refuse(socket);
            return;
        }
        try {
            socket.setTcpNoDelay(true);
        } catch (IOException e) {
            closeQuietly(socket);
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

    /**
     * Over the cap: a plain socket gets one error line written into its empty send buffer (which
     * cannot block); a TLS socket is closed at once, since writing would mean a handshake here.
     */
    private void refuse(Socket socket) {
        if (!(listener instanceof SSLServerSocket)) {
            try {
                OutputStream out = socket.getOutputStream();
                out.write((new ServerMessage.Error(NetError.SERVER_FULL, config.maxConnections
                        + " connections open").line() + "\n").getBytes(StandardCharsets.US_ASCII));
                out.flush();
            } catch (IOException ignored) {
                // The refused peer is gone already; nothing to tell it.
            }
        }
        closeQuietly(socket);
    }

    /**
     * Stops accepting, tells every client {@code error:19}, gives their writers the grace period
     * to drain, then cuts what is left and stops the timer and replay threads.
     */
    @Override
    public void close() {
        if (closing) {
            return;
        }
        closing = true;
        closeQuietly(listener);
        replayer.cancelAll();
        hub.shutdown();
        for (Connection c : connections) {
            c.closeAfter(null);
        }
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs);
        while (open.get() > 0 && System.nanoTime() < deadline) {
            sleepQuietly(10);
        }
        for (Connection c : connections) {
            c.closeNow();
        }
        timer.shutdownNow();
        replayThread.shutdownNow();
        try {
            acceptor.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        LOG.info("glovearm server stopped");
    }

    private static void sleepQuietly(long ms) {
        try {
            Thread.sleep(ms);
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
