// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.LongAdder;
import java.util.concurrent.locks.LockSupport;
import org.HdrHistogram.ConcurrentHistogram;
import org.HdrHistogram.Histogram;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.LineFramer;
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
 * delivered/expected, latency p50/p99/max (HdrHistogram) and the server's CPU time per wall
 * second. Not a unit test: run it with scripts/bench-server.sh.
 *
 * <p>Arguments: {@code [--sources 1,10,100] [--observers 1,100,1000] [--seconds 8] [--warmup-seconds 2]
 * [--rate-hz 30] [--targets glovearm,mosquitto]}.
 */
public final class LoadGenerator {
    private static final int SEQ_RANGE = 181 * 181 * 181;
    private static final long CLK_TCK = 100;

    /** One measured run of one target at one point. */
    record Result(String target, int sources, int observers, long expected, long delivered, Histogram latencyUs,
            double serverCpuPercent, int connected) {
    }

    /** What the generator needs of a server: connect observers and sources, tell its pid. */
    interface Target extends AutoCloseable {
        String name();

        long pid();

        /** Connects M observers whose every received message goes to {@code sink}; returns how many connected. */
        int connectObservers(int count, Sink sink) throws Exception;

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
        int connected = target.connectObservers(observers, sink);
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
                delivered.sum(), latencyUs, cpuPercent, connected);
    }

    /** utime + stime of a process, in clock ticks, from /proc. */
    static long cpuTicks(long pid) throws IOException {
        String stat = Files.readString(Path.of("/proc/" + pid + "/stat"));
        String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        return Long.parseLong(f[11]) + Long.parseLong(f[12]);
    }

    // ---------------------------------------------------------------- glovearm

    /** This server as users run it: {@code ServerMain} in its own JVM on 127.0.0.1. */
    static final class GloveTarget implements Target {
        private final Process process;
        private final int port;
        private final Properties tokens = new Properties();
        private final List<Socket> sockets = new ArrayList<>();
        private Selector selector;
        private Thread reader;
        private volatile boolean closed;

        GloveTarget(Path dir) throws Exception {
            port = MosquittoProcess.freePort();
            Files.createDirectories(dir);
            process = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-Xss256k", "-cp", System.getProperty("java.class.path"), ServerMain.class.getName(),
                    "--bind", "127.0.0.1", "--port", Integer.toString(port), "--data-dir", dir.toString(),
                    "--max-connections", "3000", "--idle-timeout-ms", "600000")
                    .redirectErrorStream(true).redirectOutput(dir.resolve("server.log").toFile()).start();
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
            while (true) {
                try (Socket s = new Socket(InetAddress.getLoopbackAddress(), port)) {
                    break;
                } catch (IOException notYet) {
                    if (System.nanoTime() > deadline || !process.isAlive()) {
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
            return "glovearm";
        }

        @Override
        public long pid() {
            return process.pid();
        }

        private Socket greet(String role, String name) throws IOException {
            Socket s = new Socket(InetAddress.getLoopbackAddress(), port);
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

        @Override
        public int connectObservers(int count, Sink sink) throws Exception {
            selector = Selector.open();
            for (int i = 0; i < count; i++) {
                SocketChannel ch = SocketChannel.open(new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
                ch.socket().setTcpNoDelay(true);
                ch.write(ByteBuffer.wrap(("hello v=1 role=observer name=o" + i + " token="
                        + tokens.getProperty("observer") + "\n").getBytes(StandardCharsets.US_ASCII)));
                ch.configureBlocking(false);
                ch.register(selector, SelectionKey.OP_READ, new LineFramer(NetCodec.MAX_SERVER_LINE_BYTES));
            }
            LineFramer.Sink lines = new LineFramer.Sink() {
                @Override
                public void onLine(String line) {
                    if (!line.startsWith("cmd ")) {
                        return;
                    }
                    try {
                        ServerMessage.Deliver d = (ServerMessage.Deliver) NetCodec.parseServer(line);
                        sink.onMessage(sourceIndex(d.from()), decode(d.command()), System.nanoTime());
                    } catch (NetProtocolException e) {
                        throw new IllegalStateException(line, e);
                    }
                }

                @Override
                public void onOverflow(long droppedBytes) {
                    throw new IllegalStateException("overflow");
                }
            };
            reader = new Thread(() -> readAll(lines), "bench-glovearm-observers");
            reader.setDaemon(true);
            reader.start();
            return count;
        }

        private void readAll(LineFramer.Sink lines) {
            ByteBuffer buf = ByteBuffer.allocate(64 * 1024);
            try {
                while (!closed) {
                    selector.select(200);
                    for (SelectionKey key : selector.selectedKeys()) {
                        SocketChannel ch = (SocketChannel) key.channel();
                        buf.clear();
                        int n = ch.read(buf);
                        if (n < 0) {
                            key.cancel();
                            continue;
                        }
                        ((LineFramer) key.attachment()).feed(buf.array(), 0, n, lines);
                    }
                    selector.selectedKeys().clear();
                }
            } catch (IOException e) {
                if (!closed) {
                    throw new IllegalStateException(e);
                }
            }
        }

        @Override
        public List<Publisher> connectSources(int count) throws Exception {
            List<Publisher> list = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                OutputStream out = greet("source", "s" + i).getOutputStream();
                list.add(c -> out.write(ArmCommandCodec.encodeLine(c)));
            }
            return list;
        }

        @Override
        public void close() throws Exception {
            closed = true;
            if (reader != null) {
                reader.join(2000);
            }
            if (selector != null) {
                for (SelectionKey k : selector.keys()) {
                    k.channel().close();
                }
                selector.close();
            }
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

    /** Debian's Mosquitto with HiveMQ clients: topic {@code bench/source/sN}, QoS 0. */
    static final class MosquittoTarget implements Target {
        private final MosquittoProcess broker;
        private final List<Mqtt3AsyncClient> clients = new ArrayList<>();

        MosquittoTarget(Path dir) throws Exception {
            broker = MosquittoProcess.start(dir, 3600);
        }

        @Override
        public String name() {
            return "mosquitto";
        }

        @Override
        public long pid() {
            return broker.pid();
        }

        private Mqtt3AsyncClient client(String id) {
            Mqtt3AsyncClient c = MqttClient.builder().useMqttVersion3().identifier(id)
                    .serverHost("127.0.0.1").serverPort(broker.port()).buildAsync();
            clients.add(c);
            return c;
        }

        @Override
        public int connectObservers(int count, Sink sink) throws Exception {
            int connected = 0;
            for (int batch = 0; batch < count; batch += 100) {
                List<CompletableFuture<?>> pending = new ArrayList<>();
                for (int i = batch; i < Math.min(count, batch + 100); i++) {
                    Mqtt3AsyncClient c = client("o" + i);
                    pending.add(c.connectWith().cleanSession(true).keepAlive(600).send()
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
                                    }).send()));
                }
                for (CompletableFuture<?> f : pending) {
                    f.get(30, TimeUnit.SECONDS);
                    connected++;
                }
            }
            return connected;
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
        public void close() throws Exception {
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
            broker.close();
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
        return String.format("| %d | %d | %s | %d/%d | %.4f | %.2f | %.2f | %.2f | %.0f%% |", r.sources(), r.observers(),
                r.target(), r.delivered(), r.expected(), ratio, h.getValueAtPercentile(50) / 1000.0,
                h.getValueAtPercentile(99) / 1000.0, h.getMaxValue() / 1000.0, r.serverCpuPercent());
    }

    public static void main(String[] args) throws Exception {
        int[] sources = {1, 10, 100};
        int[] observers = {1, 100, 1000};
        int seconds = 8;
        int warmup = 2;
        int rate = 30;
        String[] targets = {"glovearm", "mosquitto"};
        for (int i = 0; i + 1 < args.length; i += 2) {
            switch (args[i]) {
                case "--sources": sources = ints(args[i + 1]); break;
                case "--observers": observers = ints(args[i + 1]); break;
                case "--seconds": seconds = Integer.parseInt(args[i + 1]); break;
                case "--warmup-seconds": warmup = Integer.parseInt(args[i + 1]); break;
                case "--rate-hz": rate = Integer.parseInt(args[i + 1]); break;
                case "--targets": targets = args[i + 1].split(","); break;
                default: throw new IllegalArgumentException("unknown option " + args[i]);
            }
        }
        Path work = Files.createTempDirectory("glovearm-bench");
        LoadGenerator gen = new LoadGenerator(rate, seconds, warmup, work);
        System.out.println("| S | M | server | delivered/expected | ratio | p50 ms | p99 ms | max ms | server CPU |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        int run = 0;
        for (int s : sources) {
            for (int m : observers) {
                for (String t : targets) {
                    Path dir = work.resolve("run-" + run++);
                    try (Target target = t.equals("glovearm") ? new GloveTarget(dir) : new MosquittoTarget(dir)) {
                        System.out.println(row(gen.run(target, s, m)));
                    }
                }
            }
        }
    }
}
