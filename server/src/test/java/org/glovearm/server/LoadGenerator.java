// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.MqttClientSslConfig;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;
import io.netty.bootstrap.Bootstrap;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.Unpooled;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFuture;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelOption;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.SimpleChannelInboundHandler;
import io.netty.channel.nio.NioEventLoopGroup;
import io.netty.channel.socket.SocketChannel;
import io.netty.channel.socket.nio.NioSocketChannel;
import io.netty.handler.codec.LineBasedFrameDecoder;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslContextBuilder;
import io.netty.util.concurrent.DefaultThreadFactory;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import java.security.KeyStore;
import java.security.cert.CertificateFactory;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.LongAdder;
import java.util.concurrent.locks.LockSupport;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import org.HdrHistogram.ConcurrentHistogram;
import org.HdrHistogram.Histogram;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.auth.TokenStore;
import org.glovearm.server.cli.ServerMain;

/**
 * The side-by-side benchmark (docs/benchmarks.md, "Server"): one Java load generator drives this
 * server (run as its own JVM via {@link ServerMain}) and Debian's Mosquitto (persistence off)
 * with the same topology: S sources publishing at a fixed rate and M observers receiving all of
 * them. Each command's angles encode its sequence number, so a receiver knows the intended send
 * time of every message and latency is measured against it (no coordinated omission). Reports
 * delivered/expected, latency p50/p99/max (HdrHistogram), the server's CPU time per wall
 * second, its thread count and RSS at the end of the point, and how long the observers took to
 * connect (TCP, TLS handshake, hello or CONNECT+SUBSCRIBE, all answered; the same sliding window
 * for both servers), first with the server fresh ("cold"), then again after those connections
 * closed, with the CPU time the server and the generator spent on that second round and how much
 * of it went to their JIT compilers. Each target runs in
 * turn at each point, so a machine shared with other work loads every target alike. Not a
 * unit test: run it with scripts/bench-server.sh.
 *
 * <p>Arguments: {@code [--sources 1,10] [--observers 1,100,1000] | [--points 1x500,10x100]
 * [--seconds 8] [--warmup-seconds 2] [--rate-hz 30]
 * [--targets glovearm,glovearm-tls,mosquitto,mosquitto-tls] [--tls-dir DIR]}; the TLS targets
 * need {@code DIR} with {@code cert.pem}, {@code key.pem} (EC P-256, self-signed),
 * {@code server.p12} and {@code password} (its password), which the script makes with openssl.
 */
public final class LoadGenerator {
    private static final int SEQ_RANGE = 181 * 181 * 181;
    private static final long CLK_TCK = 100;

    /** One measured run of one target at one point. */
    record Result(String target, int sources, int observers, long expected, long delivered, Histogram latencyUs,
            double serverCpuPercent, int connected, long coldSetupMs, long setupMs, long setupServerCpuMs, long setupServerJitMs, long setupGeneratorCpuMs,
            long setupGeneratorJitMs,
            int serverThreads, long serverRssMb) {
    }

    /** The benchmark's certificate, made by scripts/bench-server.sh; both servers and all clients use it. */
    record TlsFiles(Path certPem, Path keyPem, Path keyStore, Path passwordFile) {
        static TlsFiles in(Path dir) {
            return new TlsFiles(dir.resolve("cert.pem"), dir.resolve("key.pem"), dir.resolve("server.p12"),
                    dir.resolve("password"));
        }

        /** Trusts exactly the benchmark's certificate. */
        TrustManagerFactory trust() throws Exception {
            KeyStore ks = KeyStore.getInstance(KeyStore.getDefaultType());
            ks.load(null, null);
            try (InputStream in = Files.newInputStream(certPem)) {
                ks.setCertificateEntry("bench", CertificateFactory.getInstance("X.509").generateCertificate(in));
            }
            TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
            tmf.init(ks);
            return tmf;
        }

        /** A TLS 1.3 client context for blocking sockets. */
        SSLContext clientContext() throws Exception {
            SSLContext ctx = SSLContext.getInstance("TLSv1.3");
            ctx.init(null, trust().getTrustManagers(), null);
            return ctx;
        }
    }

    /** Connections the generator keeps in flight while it connects observers, below both servers' listen backlogs. */
    static final int CONNECT_WINDOW = 100;

    /** Starts one observer's connection; the future completes once the server has answered its subscription. */
    interface Connect {
        CompletableFuture<?> start(int index) throws Exception;
    }

    /**
     * The one way both targets connect their observers: {@link #CONNECT_WINDOW} in flight, the next
     * started as soon as any one is set up (a sliding window, never waiting for a whole batch), from
     * this thread while the clients' own event loops do the TCP, TLS and protocol work. Returns once
     * all are set up; fails on the first that fails, or after 60 s.
     */
    static int connectWindowed(int count, Connect connect) throws Exception {
        Semaphore window = new Semaphore(CONNECT_WINDOW);
        CountDownLatch setUp = new CountDownLatch(count);
        CompletableFuture<Void> failed = new CompletableFuture<>();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        for (int i = 0; i < count; i++) {
            while (!window.tryAcquire(100, TimeUnit.MILLISECONDS)) {
                checkSetUp(failed, deadline, setUp, count);
            }
            checkSetUp(failed, deadline, setUp, count);
            connect.start(i).whenComplete((ok, error) -> {
                if (error != null) {
                    failed.completeExceptionally(error);
                }
                setUp.countDown();
                window.release();
            });
        }
        while (!setUp.await(100, TimeUnit.MILLISECONDS)) {
            checkSetUp(failed, deadline, setUp, count);
        }
        checkSetUp(failed, deadline, setUp, count);
        return count;
    }

    private static void checkSetUp(CompletableFuture<Void> failed, long deadline, CountDownLatch setUp, int count)
            throws Exception {
        if (failed.isCompletedExceptionally()) {
            failed.get();
        }
        if (System.nanoTime() > deadline) {
            throw new IOException((count - setUp.getCount()) + " of " + count + " observers set up in 60 s");
        }
    }

    /** What the generator needs of a server: connect observers and sources, tell its pid. */
    interface Target extends AutoCloseable {
        String name();

        long pid();

        /**
         * Connects M observers named {@code prefix0..} whose every received message goes to
         * {@code sink}; returns how many connected.
         */
        int connectObservers(String prefix, int count, Sink sink) throws Exception;

        /** Closes every observer connected so far and waits until each is closed. */
        void closeObservers() throws Exception;

        List<Publisher> connectSources(int count) throws Exception;

        @Override
        void close() throws Exception;
    }

    /** Receives a decoded message: which source, which sequence number, when. */
    interface Sink {
        void onMessage(int source, int seq, long nowNanos);
    }

    interface Publisher {
        void publish(ArmCommand command) throws IOException;
    }

    private final int rateHz;
    private final int seconds;
    private final int warmupSeconds;
    private final Path workDir;

    LoadGenerator(int rateHz, int seconds, int warmupSeconds, Path workDir) {
        this.rateHz = rateHz;
        this.seconds = seconds;
        this.warmupSeconds = warmupSeconds;
        this.workDir = workDir;
    }

    static ArmCommand encode(int seq) {
        return new ArmCommand(seq / (181 * 181), (seq / 181) % 181, seq % 181);
    }

    static int decode(ArmCommand c) {
        return c.xDeg() * 181 * 181 + c.yDeg() * 181 + c.zDeg();
    }

    static int sourceIndex(String name) {
        return Integer.parseInt(name.substring(1));
    }

    Result run(Target target, int sources, int observers) throws Exception {
        long periodNanos = 1_000_000_000L / rateHz;
        int warmupMessages = warmupSeconds * rateHz;
        int totalMessages = (warmupSeconds + seconds) * rateHz;
        if (totalMessages >= SEQ_RANGE) {
            throw new IllegalArgumentException("run too long for the sequence encoding");
        }
        Histogram latencyUs = new ConcurrentHistogram(TimeUnit.SECONDS.toMicros(60), 3);
        LongAdder delivered = new LongAdder();
        long[] startNanos = new long[1];
        Sink sink = (source, seq, now) -> {
            if (seq < warmupMessages) {
                return;
            }
            long intended = startNanos[0] + seq * periodNanos + source * periodNanos / sources;
            latencyUs.recordValue(Math.max(0, Math.min(latencyUs.getHighestTrackableValue(), (now - intended) / 1000)));
            delivered.increment();
        };
        // A warm-up round of the same connections, closed again: a fresh JVM (this server's, and
        // the generator's own) compiles its connection path during its first thousand or so
        // connections, which Mosquitto, in C, does not. Both rounds are reported.
        long coldStart = System.nanoTime();
        target.connectObservers("w", observers, (source, seq, now) -> { });
        long coldSetupMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - coldStart);
        target.closeObservers();
        long self = ProcessHandle.current().pid();
        long setupServerTicks = cpuTicks(target.pid());
        long setupJitTicks = jitTicks(target.pid());
        long setupSelfTicks = cpuTicks(self);
        long setupSelfJitTicks = jitTicks(self);
        long setupStart = System.nanoTime();
        int connected = target.connectObservers("o", observers, sink);
        long setupMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - setupStart);
        long setupServerCpuMs = (cpuTicks(target.pid()) - setupServerTicks) * 1000 / CLK_TCK;
        long setupServerJitMs = (jitTicks(target.pid()) - setupJitTicks) * 1000 / CLK_TCK;
        long setupGeneratorCpuMs = (cpuTicks(self) - setupSelfTicks) * 1000 / CLK_TCK;
        long setupGeneratorJitMs = (jitTicks(self) - setupSelfJitTicks) * 1000 / CLK_TCK;
        List<Publisher> publishers = target.connectSources(sources);
        Thread.sleep(500);
        startNanos[0] = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(100);
        long cpuBefore = -1;
        long cpuWallStart = 0;
        for (int seq = 0; seq < totalMessages; seq++) {
            if (seq == warmupMessages) {
                cpuBefore = cpuTicks(target.pid());
                cpuWallStart = System.nanoTime();
            }
            ArmCommand command = encode(seq);
            for (int s = 0; s < sources; s++) {
                long due = startNanos[0] + seq * periodNanos + s * periodNanos / sources;
                long wait = due - System.nanoTime();
                if (wait > 0) {
                    LockSupport.parkNanos(wait);
                }
                publishers.get(s).publish(command);
            }
        }
        long cpuAfter = cpuTicks(target.pid());
        double wallSeconds = (System.nanoTime() - cpuWallStart) / 1e9;
        long expected = (long) sources * connected * seconds * rateHz;
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        while (delivered.sum() < expected && System.nanoTime() < deadline) {
            Thread.sleep(20);
        }
        double cpuPercent = 100.0 * (cpuAfter - cpuBefore) / CLK_TCK / wallSeconds;
        return new Result(target.name(), sources, observers, (long) sources * observers * seconds * rateHz,
                delivered.sum(), latencyUs, cpuPercent, connected, coldSetupMs, setupMs, setupServerCpuMs, setupServerJitMs, setupGeneratorCpuMs,
                setupGeneratorJitMs, procStatus(target.pid(), "Threads:"),
                procStatus(target.pid(), "VmRSS:") / 1024);
    }

    /** A number from /proc/PID/status ({@code Threads:}, {@code VmRSS:} in kB). */
    static int procStatus(long pid, String field) throws IOException {
        for (String line : Files.readAllLines(Path.of("/proc/" + pid + "/status"))) {
            if (line.startsWith(field)) {
                return Integer.parseInt(line.substring(field.length()).trim().split("\\s+")[0]);
            }
        }
        throw new IOException(field + " missing from /proc/" + pid + "/status");
    }

    /**
     * utime + stime of the process's JIT compiler threads ({@code C1/C2 CompilerThre}), in clock
     * ticks, from /proc: how much of a fresh JVM's CPU is warming up rather than serving. 0 for a
     * process without them (Mosquitto).
     */
    static long jitTicks(long pid) throws IOException {
        long ticks = 0;
        try (var tasks = Files.list(Path.of("/proc/" + pid + "/task"))) {
            for (Path task : (Iterable<Path>) tasks::iterator) {
                String stat;
                try {
                    stat = Files.readString(task.resolve("stat"));
                } catch (IOException threadEnded) {
                    continue;
                }
                String comm = stat.substring(stat.indexOf('(') + 1, stat.lastIndexOf(')'));
                if (comm.contains("CompilerThre")) {
                    String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
                    ticks += Long.parseLong(f[11]) + Long.parseLong(f[12]);
                }
            }
        }
        return ticks;
    }

    /** utime + stime of a process, in clock ticks, from /proc. */
    static long cpuTicks(long pid) throws IOException {
        String stat = Files.readString(Path.of("/proc/" + pid + "/stat"));
        String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        return Long.parseLong(f[11]) + Long.parseLong(f[12]);
    }

    // ---------------------------------------------------------------- glovearm

    /**
     * This server as users run it: {@code ServerMain} in its own JVM on 127.0.0.1, plain or with
     * the benchmark's key store. Observers are Netty clients on two event-loop threads (TLS by
     * Netty's default provider, as for the HiveMQ clients), sources blocking JDK sockets.
     */
    static final class GloveTarget implements Target {
        private final Process process;
        private final int port;
        private final Properties tokens = new Properties();
        private final List<Socket> sockets = new ArrayList<>();
        private final TlsFiles tls;
        private final EventLoopGroup clientLoops = new NioEventLoopGroup(2, new DefaultThreadFactory("bench-observers", true));
        private final List<Channel> observers = new ArrayList<>();
        private final SslContext ssl;

        GloveTarget(Path dir, TlsFiles tls) throws Exception {
            this.tls = tls;
            // Netty's default provider, as the HiveMQ clients of the Mosquitto target get it:
            // BoringSSL where netty-tcnative loads, so both servers face the same client TLS.
            ssl = tls == null ? null : SslContextBuilder.forClient()
                    .trustManager(tls.trust()).protocols("TLSv1.3").build();
            port = MosquittoProcess.freePort();
            Files.createDirectories(dir);
            List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-Xss256k", "-cp", System.getProperty("java.class.path"), ServerMain.class.getName(),
                    "--bind", "127.0.0.1", "--port", Integer.toString(port), "--data-dir", dir.toString(),
                    "--max-connections", "3000", "--idle-timeout-ms", "600000"));
            if (tls != null) {
                command.addAll(List.of("--tls-keystore", tls.keyStore().toString(),
                        "--tls-password-file", tls.passwordFile().toString()));
            }
            process = new ProcessBuilder(command)
                    .redirectErrorStream(true).redirectOutput(dir.resolve("server.log").toFile()).start();
            // A JVM starting on a machine loaded by other builds can take tens of seconds.
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(90);
            while (true) {
                try (Socket s = new Socket(InetAddress.getLoopbackAddress(), port)) {
                    break;
                } catch (IOException notYet) {
                    if (System.nanoTime() > deadline || !process.isAlive()) {
                        process.destroyForcibly();
                        throw new IOException("server did not start; see " + dir.resolve("server.log"));
                    }
                    Thread.sleep(50);
                }
            }
            try (InputStream in = Files.newInputStream(dir.resolve(TokenStore.FILE_NAME))) {
                tokens.load(in);
            }
        }

        @Override
        public String name() {
            return tls == null ? "glovearm" : "glovearm TLS";
        }

        @Override
        public long pid() {
            return process.pid();
        }

        private Socket greet(String role, String name) throws Exception {
            Socket s = tls == null ? new Socket(InetAddress.getLoopbackAddress(), port)
                    : tls.clientContext().getSocketFactory().createSocket(InetAddress.getLoopbackAddress(), port);
            s.setTcpNoDelay(true);
            s.setSoTimeout(10_000);
            OutputStream out = s.getOutputStream();
            out.write(("hello v=1 role=" + role + " name=" + name + " token=" + tokens.getProperty(role) + "\n")
                    .getBytes(StandardCharsets.US_ASCII));
            out.flush();
            InputStream in = s.getInputStream();
            StringBuilder line = new StringBuilder();
            for (int b = in.read(); b != '\n'; b = in.read()) {
                if (b < 0) {
                    throw new IOException("closed before welcome");
                }
                line.append((char) b);
            }
            if (!line.toString().startsWith("welcome")) {
                throw new IOException("refused: " + line);
            }
            sockets.add(s);
            return s;
        }

        /** Connects the observers through {@link #connectWindowed}; each is set up once it is welcomed. */
        @Override
        public int connectObservers(String prefix, int count, Sink sink) throws Exception {
            Bootstrap b = new Bootstrap().group(clientLoops).channel(NioSocketChannel.class)
                    .option(ChannelOption.TCP_NODELAY, true);
            return connectWindowed(count, i -> {
                CompletableFuture<Void> welcomed = new CompletableFuture<>();
                String hello = "hello v=1 role=observer name=" + prefix + i + " token=" + tokens.getProperty("observer") + "\n";
                Bootstrap one = b.clone().handler(new ChannelInitializer<SocketChannel>() {
                    @Override
                    protected void initChannel(SocketChannel ch) {
                        if (ssl != null) {
                            ch.pipeline().addLast(ssl.newHandler(ch.alloc(), "127.0.0.1", port));
                        }
                        ch.pipeline().addLast(new LineBasedFrameDecoder(64 * 1024),
                                new ObserverHandler(sink, () -> welcomed.complete(null)));
                    }
                });
                ChannelFuture f = one.connect(InetAddress.getLoopbackAddress(), port);
                observers.add(f.channel());
                f.addListener(done -> {
                    if (done.isSuccess()) {
                        f.channel().writeAndFlush(Unpooled.copiedBuffer(hello, StandardCharsets.US_ASCII));
                    } else {
                        welcomed.completeExceptionally(done.cause());
                    }
                });
                return welcomed;
            });
        }

        @Override
        public void closeObservers() throws Exception {
            for (Channel c : observers) {
                c.close();
            }
            for (Channel c : observers) {
                c.closeFuture().await(10, TimeUnit.SECONDS);
            }
            observers.clear();
        }

        /** One observer: counts its welcome, then hands every {@code cmd} line to the sink. */
        private static final class ObserverHandler extends SimpleChannelInboundHandler<ByteBuf> {
            private final Sink sink;
            private final Runnable onWelcome;

            ObserverHandler(Sink sink, Runnable onWelcome) {
                this.sink = sink;
                this.onWelcome = onWelcome;
            }

            @Override
            protected void channelRead0(ChannelHandlerContext ctx, ByteBuf msg) throws NetProtocolException {
                long now = System.nanoTime();
                String line = msg.toString(StandardCharsets.US_ASCII);
                if (line.startsWith("cmd ")) {
                    ServerMessage.Deliver d = (ServerMessage.Deliver) NetCodec.parseServer(line);
                    sink.onMessage(sourceIndex(d.from()), decode(d.command()), now);
                } else if (line.startsWith("welcome")) {
                    onWelcome.run();
                } else {
                    throw new IllegalStateException("observer got " + line);
                }
            }
        }

        @Override
        public List<Publisher> connectSources(int count) throws Exception {
            List<Publisher> list = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                OutputStream out = greet("source", "s" + i).getOutputStream();
                list.add(c -> {
                    out.write(ArmCommandCodec.encodeLine(c));
                    out.flush();
                });
            }
            return list;
        }

        @Override
        public void close() throws Exception {
            for (Channel c : observers) {
                c.close();
            }
            clientLoops.shutdownGracefully(0, 1, TimeUnit.SECONDS).await(5, TimeUnit.SECONDS);
            for (Socket s : sockets) {
                s.close();
            }
            process.destroy();
            if (!process.waitFor(10, TimeUnit.SECONDS)) {
                process.destroyForcibly();
            }
        }
    }

    // ---------------------------------------------------------------- mosquitto

    /** Debian's Mosquitto with HiveMQ clients: topic {@code bench/source/sN}, QoS 0; plain or TLS 1.3. */
    static final class MosquittoTarget implements Target {
        private final MosquittoProcess broker;
        private final TlsFiles tls;
        private final MqttClientSslConfig ssl;
        private final List<Mqtt3AsyncClient> clients = new ArrayList<>();

        MosquittoTarget(Path dir, TlsFiles tls) throws Exception {
            this.tls = tls;
            this.broker = tls == null ? MosquittoProcess.start(dir, 3600)
                    : MosquittoProcess.startTls(dir, tls.certPem(), tls.keyPem(), 3600);
            this.ssl = tls == null ? null
                    : MqttClientSslConfig.builder().trustManagerFactory(tls.trust()).protocols(List.of("TLSv1.3")).build();
        }

        @Override
        public String name() {
            return tls == null ? "mosquitto" : "mosquitto TLS";
        }

        @Override
        public long pid() {
            return broker.pid();
        }

        private Mqtt3AsyncClient client(String id) {
            Mqtt3AsyncClient c = MqttClient.builder().useMqttVersion3().identifier(id)
                    .serverHost("127.0.0.1").serverPort(broker.port()).sslConfig(ssl).buildAsync();
            clients.add(c);
            return c;
        }

        /** Connects the observers through {@link #connectWindowed}; each is set up once its SUBSCRIBE is acknowledged. */
        @Override
        public int connectObservers(String prefix, int count, Sink sink) throws Exception {
            return connectWindowed(count, i -> {
                Mqtt3AsyncClient c = client(prefix + i);
                return c.connectWith().cleanSession(true).keepAlive(600).send()
                        .thenCompose(ack -> c.subscribeWith().topicFilter("bench/source/+").qos(MqttQos.AT_MOST_ONCE)
                                .callback(p -> {
                                    String topic = p.getTopic().toString();
                                    try {
                                        ArmCommand cmd = ArmCommandCodec.parse(
                                                new String(p.getPayloadAsBytes(), StandardCharsets.US_ASCII));
                                        sink.onMessage(sourceIndex(topic.substring(topic.lastIndexOf('/') + 1)),
                                                decode(cmd), System.nanoTime());
                                    } catch (ProtocolException e) {
                                        throw new IllegalStateException(e);
                                    }
                                }).send());
            });
        }

        @Override
        public List<Publisher> connectSources(int count) throws Exception {
            List<Publisher> list = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                Mqtt3AsyncClient c = client("s" + i);
                c.connectWith().cleanSession(true).keepAlive(600).send().get(30, TimeUnit.SECONDS);
                String topic = "bench/source/s" + i;
                list.add(cmd -> c.publishWith().topic(topic).qos(MqttQos.AT_MOST_ONCE)
                        .payload(ArmCommandCodec.format(cmd).getBytes(StandardCharsets.US_ASCII)).send());
            }
            return list;
        }

        @Override
        public void closeObservers() throws Exception {
            disconnectAll();
        }

        @Override
        public void close() throws Exception {
            disconnectAll();
            broker.close();
        }

        /** Disconnects every client so far (observers and sources) and forgets them. */
        private void disconnectAll() {
            List<CompletableFuture<Void>> closing = new ArrayList<>();
            for (Mqtt3AsyncClient c : clients) {
                closing.add(c.disconnect());
            }
            for (CompletableFuture<Void> f : closing) {
                try {
                    f.get(10, TimeUnit.SECONDS);
                } catch (Exception alreadyGone) {
                    // A client the broker dropped under load is gone already.
                }
            }
            clients.clear();
        }
    }

    // ---------------------------------------------------------------- main

    private static int[] ints(String csv) {
        String[] parts = csv.split(",");
        int[] out = new int[parts.length];
        for (int i = 0; i < parts.length; i++) {
            out[i] = Integer.parseInt(parts[i].trim());
        }
        return out;
    }

    static String row(Result r) {
        Histogram h = r.latencyUs();
        double ratio = r.expected() == 0 ? 0 : (double) r.delivered() / r.expected();
        return String.format("| %d | %d | %s | %d/%d | %.4f | %.2f | %.2f | %.2f | %.0f%% | %d | %d | %d | %d | %d (%d) / %d (%d) |", r.sources(),
                r.observers(), r.target(), r.delivered(), r.expected(), ratio, h.getValueAtPercentile(50) / 1000.0,
                h.getValueAtPercentile(99) / 1000.0, h.getMaxValue() / 1000.0, r.serverCpuPercent(), r.serverThreads(),
                r.serverRssMb(), r.coldSetupMs(), r.setupMs(), r.setupServerCpuMs(), r.setupServerJitMs(),
                r.setupGeneratorCpuMs(), r.setupGeneratorJitMs());
    }

    public static void main(String[] args) throws Exception {
        int[] sources = {1, 10, 100};
        int[] observers = {1, 100, 1000};
        List<int[]> points = null;
        int seconds = 8;
        int warmup = 2;
        int rate = 30;
        String[] targets = {"glovearm", "mosquitto"};
        Path tlsDir = null;
        for (int i = 0; i + 1 < args.length; i += 2) {
            switch (args[i]) {
                case "--sources": sources = ints(args[i + 1]); break;
                case "--observers": observers = ints(args[i + 1]); break;
                case "--points":
                    points = new ArrayList<>();
                    for (String p : args[i + 1].split(",")) {
                        String[] sm = p.trim().split("x");
                        points.add(new int[] {Integer.parseInt(sm[0]), Integer.parseInt(sm[1])});
                    }
                    break;
                case "--seconds": seconds = Integer.parseInt(args[i + 1]); break;
                case "--warmup-seconds": warmup = Integer.parseInt(args[i + 1]); break;
                case "--rate-hz": rate = Integer.parseInt(args[i + 1]); break;
                case "--targets": targets = args[i + 1].split(","); break;
                case "--tls-dir": tlsDir = Path.of(args[i + 1]); break;
                default: throw new IllegalArgumentException("unknown option " + args[i]);
            }
        }
        if (points == null) {
            points = new ArrayList<>();
            for (int s : sources) {
                for (int m : observers) {
                    points.add(new int[] {s, m});
                }
            }
        }
        TlsFiles tls = tlsDir == null ? null : TlsFiles.in(tlsDir);
        Path work = Files.createTempDirectory("glovearm-bench");
        LoadGenerator gen = new LoadGenerator(rate, seconds, warmup, work);
        System.out.println("| S | M | server | delivered/expected | ratio | p50 ms | p99 ms | max ms | server CPU"
                + " | threads | RSS MB | connect M ms, cold | connect M ms"
                + " | its CPU ms: server (JIT) / generator (JIT) |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        int run = 0;
        for (int[] point : points) {
            for (String t : targets) {
                Path dir = work.resolve("run-" + run++);
                boolean secure = t.endsWith("-tls");
                if (secure && tls == null) {
                    throw new IllegalArgumentException(t + " needs --tls-dir (scripts/bench-server.sh makes one)");
                }
                try (Target target = t.startsWith("glovearm") ? new GloveTarget(dir, secure ? tls : null)
                        : new MosquittoTarget(dir, secure ? tls : null)) {
                    System.out.println(row(gen.run(target, point[0], point[1])));
                }
            }
        }
    }
}
