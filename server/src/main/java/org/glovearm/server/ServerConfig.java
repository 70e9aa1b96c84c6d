// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import java.io.PrintStream;
import java.net.InetAddress;
import java.nio.file.Path;
import java.time.Clock;
import java.util.Objects;
import java.util.function.LongSupplier;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.bridge.MqttConfig;
import org.glovearm.server.hub.HubConfig;
import org.glovearm.server.recording.RecordingStore;
import org.glovearm.server.transport.TlsConfig;
import org.glovearm.server.transport.TransportConfig;

/**
 * Everything {@link GloveServer#start} needs. Built with {@link #builder}; every value has a
 * default fit for a LAN with a few gloves and arms and a thousand observers. The clocks are
 * injected so that tests and replays need not read the wall clock.
 */
public final class ServerConfig {
    /** The port {@link ServerMain} binds when none is given. */
    public static final int DEFAULT_PORT = 7077;

    final InetAddress bindAddress;
    final int port;
    final Path dataDir;
    final Tokens tokens;
    final boolean allowAnonymousObservers;
    final int maxConnections;
    final long idleTimeoutMs;
    final long handshakeTimeoutMs;
    final int replyQueueCapacity;
    final int observerStreamDepth;
    final int strikeBurst;
    final double strikesLeakPerSecond;
    final long closeGraceMs;
    final TlsConfig tls;
    final MqttConfig mqtt;
    final RecordingStore recordings;
    final LongSupplier nanoClock;
    final Clock wallClock;
    final PrintStream announce;

    private ServerConfig(Builder b) {
        bindAddress = b.bindAddress;
        port = b.port;
        dataDir = b.dataDir;
        tokens = b.tokens;
        allowAnonymousObservers = b.allowAnonymousObservers;
        maxConnections = b.maxConnections;
        idleTimeoutMs = b.idleTimeoutMs;
        handshakeTimeoutMs = b.handshakeTimeoutMs;
        replyQueueCapacity = b.replyQueueCapacity;
        observerStreamDepth = b.observerStreamDepth;
        strikeBurst = b.strikeBurst;
        strikesLeakPerSecond = b.strikesLeakPerSecond;
        closeGraceMs = b.closeGraceMs;
        tls = b.tls;
        mqtt = b.mqtt;
        recordings = b.recordings;
        nanoClock = b.nanoClock;
        wallClock = b.wallClock;
        announce = b.announce;
    }

    /** A builder bound to 127.0.0.1 on an ephemeral port, keeping tokens and recordings in {@code dataDir}. */
    public static Builder builder(Path dataDir) {
        return new Builder(dataDir);
    }

    public Path dataDir() {
        return dataDir;
    }

    /** The hub's share of this configuration. */
    HubConfig hubConfig() {
        return new HubConfig(allowAnonymousObservers, idleTimeoutMs, handshakeTimeoutMs, observerStreamDepth,
                strikeBurst, strikesLeakPerSecond, nanoClock, wallClock);
    }

    /** The transports' share of this configuration. */
    TransportConfig transportConfig() {
        return new TransportConfig(bindAddress, port, maxConnections, replyQueueCapacity, closeGraceMs, tls,
                hubConfig());
    }

    /** Builds a {@link ServerConfig}; setters return the builder. */
    public static final class Builder {
        private InetAddress bindAddress = InetAddress.getLoopbackAddress();
        private int port;
        private final Path dataDir;
        private Tokens tokens;
        private boolean allowAnonymousObservers;
        private int maxConnections = 1100;
        private long idleTimeoutMs = 60_000;
        private long handshakeTimeoutMs = 5_000;
        private int replyQueueCapacity = 64;
        private int observerStreamDepth = 8;
        private int strikeBurst = 10;
        private double strikesLeakPerSecond = 1.0;
        private long closeGraceMs = 2_000;
        private TlsConfig tls;
        private MqttConfig mqtt;
        private RecordingStore recordings;
        private LongSupplier nanoClock = System::nanoTime;
        private Clock wallClock = Clock.systemUTC();
        private PrintStream announce = System.out;

        private Builder(Path dataDir) {
            this.dataDir = Objects.requireNonNull(dataDir, "dataDir");
        }

        public Builder bindAddress(InetAddress address) {
            this.bindAddress = Objects.requireNonNull(address);
            return this;
        }

        /** 0 picks a free port; {@link GloveServer#port()} tells which. */
        public Builder port(int port) {
            if (port < 0 || port > 65535) {
                throw new IllegalArgumentException("port " + port + " outside 0..65535");
            }
            this.port = port;
            return this;
        }

        /** Uses these tokens instead of the data directory's token file (tests, demo). */
        public Builder tokens(Tokens tokens) {
            this.tokens = tokens;
            return this;
        }

        /** Admits a client without a valid token as a read-only observer instead of refusing it. */
        public Builder allowAnonymousObservers(boolean allow) {
            this.allowAnonymousObservers = allow;
            return this;
        }

        public Builder maxConnections(int max) {
            this.maxConnections = (int) positive(max, "maxConnections");
            return this;
        }

        /** A client that completes no line for this long is disconnected; clients ping within it. */
        public Builder idleTimeoutMs(long ms) {
            this.idleTimeoutMs = positive(ms, "idleTimeoutMs");
            return this;
        }

        /** Time a new connection has to complete its hello line. */
        public Builder handshakeTimeoutMs(long ms) {
            this.handshakeTimeoutMs = positive(ms, "handshakeTimeoutMs");
            return this;
        }

        /** Replies (not stream lines) queued for a client before it counts as not reading. */
        public Builder replyQueueCapacity(int capacity) {
            this.replyQueueCapacity = (int) positive(capacity, "replyQueueCapacity");
            return this;
        }

        /**
         * Unsent commands kept per source for an observer before the oldest is dropped (arms
         * always keep only the newest). Eight at 30 Hz rides out a 250 ms stall of the reader.
         */
        public Builder observerStreamDepth(int depth) {
            this.observerStreamDepth = (int) positive(depth, "observerStreamDepth");
            return this;
        }

        /** Bad lines tolerated in a burst, and how many per second are forgiven. */
        public Builder strikes(int burst, double leakPerSecond) {
            this.strikeBurst = (int) positive(burst, "burst");
            this.strikesLeakPerSecond = leakPerSecond;
            return this;
        }

        /** How long a kicked client's last line may take to drain before the socket is cut. */
        public Builder closeGraceMs(long ms) {
            this.closeGraceMs = positive(ms, "closeGraceMs");
            return this;
        }

        public Builder tls(TlsConfig tls) {
            this.tls = tls;
            return this;
        }

        /** Bridges every source stream to this broker and takes arm commands from it. */
        public Builder mqtt(MqttConfig mqtt) {
            this.mqtt = mqtt;
            return this;
        }

        /** Keeps recordings here instead of in the data directory's files (tests: a slow disk). */
        public Builder recordings(RecordingStore store) {
            this.recordings = store;
            return this;
        }

        public Builder clocks(LongSupplier nanoClock, Clock wallClock) {
            this.nanoClock = Objects.requireNonNull(nanoClock);
            this.wallClock = Objects.requireNonNull(wallClock);
            return this;
        }

        /** Where newly generated tokens are printed, once. */
        public Builder announce(PrintStream out) {
            this.announce = Objects.requireNonNull(out);
            return this;
        }

        public ServerConfig build() {
            return new ServerConfig(this);
        }

        private static long positive(long v, String what) {
            if (v <= 0) {
                throw new IllegalArgumentException(what + " must be positive: " + v);
            }
            return v;
        }
    }
}
