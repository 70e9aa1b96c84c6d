package org.glovearm.server;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.server.auth.TokenStore;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.bridge.MqttBridge;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.recording.FileRecordingStore;
import org.glovearm.server.recording.RecordingDesk;
import org.glovearm.server.recording.RecordingStore;
import org.glovearm.server.recording.Replayer;
import org.glovearm.server.transport.TransportGate;
import org.glovearm.server.transport.Transports;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The multi-client server (plain TCP or TLS, and the web app through {@link #gate}). {@link #start}
 * binds and returns at once; clients are served by the {@link Transports} (a few event-loop
 * threads for every connection) in front of the transport-independent {@link Hub}. The lead's
 * end-to-end test and the demo call it in-process; {@link ServerMain} runs it from the command line.
 */
public final class GloveServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(GloveServer.class);

    private final ServerConfig config;
    private final Tokens tokens;
    private final Hub hub;
    private final RecordingDesk desk;
    private final Replayer replayer;
    private final ScheduledExecutorService replayThread;
    private final MqttBridge bridge;
    private Transports transports;
    private volatile boolean closing;

    private GloveServer(ServerConfig config, Tokens tokens, RecordingDesk desk) {
        this.config = config;
        this.tokens = tokens;
        this.desk = desk;
        this.hub = new Hub(config.hubConfig(), tokens, desk);
        this.replayThread = Executors.newSingleThreadScheduledExecutor(r -> new Thread(r, "glovearm-replay"));
        this.replayer = new Replayer((step, delayNanos) -> replayThread.schedule(step, delayNanos, TimeUnit.NANOSECONDS),
                config.nanoClock, hub::deliverToArm);
        hub.replayer(replayer);
        this.bridge = config.mqtt == null ? null : new MqttBridge(config.mqtt, hub::deliverToArm);
        if (bridge != null) {
            hub.addTap(bridge);
        }
    }

    /** Loads or creates the tokens, binds, and starts accepting. */
    public static GloveServer start(ServerConfig config) throws IOException {
        Tokens tokens = config.tokens != null ? config.tokens : TokenStore.loadOrCreate(config.dataDir, config.announce);
        RecordingStore store = config.recordings != null ? config.recordings : new FileRecordingStore(config.dataDir);
        GloveServer server = new GloveServer(config, tokens,
                new RecordingDesk(store, RecordingDesk.DEFAULT_APPEND_CAPACITY));
        try {
            server.transports = new Transports(config.transportConfig(), server.hub);
        } catch (IOException | RuntimeException e) {
            server.stopThreads();
            throw e;
        }
        if (server.bridge != null) {
            server.bridge.start();
        }
        LOG.info("glovearm server listening on {}:{}{}", config.bindAddress.getHostAddress(), server.port(),
                config.tls != null ? " (TLS)" : "");
        return server;
    }

    public int port() {
        return transports.tcp().port();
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
        return transports.tcp().openConnections();
    }

    /** Connections refused because the cap was reached. */
    public long refusedConnections() {
        return transports.tcp().refusedConnections();
    }

    /** The MQTT bridge, or null when none is configured. */
    MqttBridge bridge() {
        return bridge;
    }

    /**
     * The doorway for listeners other than TCP (the web app): they are served on this server's
     * event loops and route through its hub with its limits, clocks and TLS.
     */
    public TransportGate gate() {
        return transports.gate();
    }

    /** For tests in this package that look inside a session. */
    Hub hub() {
        return hub;
    }

    /**
     * Stops accepting, tells every client {@code error:19}, gives them the grace period to drain,
     * then cuts what is left, closes the recordings and stops the event-loop, replay, recording and
     * MQTT threads.
     */
    @Override
    public void close() {
        if (closing) {
            return;
        }
        closing = true;
        replayer.cancelAll();
        hub.shutdown();
        transports.close();
        stopThreads();
        LOG.info("glovearm server stopped");
    }

    private void stopThreads() {
        replayThread.shutdownNow();
        desk.close();
        if (bridge != null) {
            bridge.close();
        }
    }
}
