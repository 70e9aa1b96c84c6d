package org.glovearm.server;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Debian's mosquitto, started on 127.0.0.1 with its own config (persistence off) on a free port.
 * It runs under {@code timeout} so that it ends by itself even if the JVM that started it dies.
 */
final class MosquittoProcess implements AutoCloseable {
    static final String BINARY = "/usr/sbin/mosquitto";
    private final Process process;
    private final int port;

    private MosquittoProcess(Process process, int port) {
        this.process = process;
        this.port = port;
    }

    static boolean installed() {
        return Files.isExecutable(Path.of(BINARY));
    }

    /** Starts on a free port; waits until it accepts connections. */
    static MosquittoProcess start(Path dir, long maxLifetimeSeconds) throws IOException, InterruptedException {
        return start(dir, freePort(), maxLifetimeSeconds);
    }

    /** Starts on {@code port} (a restart on the same port); waits until it accepts connections. */
    static MosquittoProcess start(Path dir, int port, long maxLifetimeSeconds) throws IOException, InterruptedException {
        return start(dir, port, maxLifetimeSeconds, List.of());
    }

    /**
     * Starts a TLS listener on a free port: TLS 1.3 only, with the PEM certificate and key
     * that {@code scripts/bench-server.sh} makes (EC P-256, self-signed).
     */
    static MosquittoProcess startTls(Path dir, Path certPem, Path keyPem, long maxLifetimeSeconds)
            throws IOException, InterruptedException {
        return start(dir, freePort(), maxLifetimeSeconds, List.of("certfile " + certPem.toAbsolutePath(),
                "keyfile " + keyPem.toAbsolutePath(), "tls_version tlsv1.3"));
    }

    /** {@code listenerLines} follow the listener line, so they configure it (TLS). */
    private static MosquittoProcess start(Path dir, int port, long maxLifetimeSeconds, List<String> listenerLines)
            throws IOException, InterruptedException {
        Files.createDirectories(dir);
        Path conf = dir.resolve("mosquitto-" + port + ".conf");
        List<String> lines = new ArrayList<>();
        lines.add("listener " + port + " 127.0.0.1");
        lines.addAll(listenerLines);
        Files.writeString(conf, String.join("\n", lines) + "\n" + String.join("\n",
                "allow_anonymous true",
                "persistence false",
                "max_queued_messages 1000",
                "log_dest stderr",
                "log_type error",
                "log_type warning",
                ""));
        Process p = new ProcessBuilder("timeout", "--signal=TERM", Long.toString(maxLifetimeSeconds), BINARY, "-c", conf.toString())
                .redirectErrorStream(true)
                .redirectOutput(dir.resolve("mosquitto-" + port + ".log").toFile())
                .start();
        MosquittoProcess m = new MosquittoProcess(p, port);
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (System.nanoTime() < deadline) {
            if (!p.isAlive()) {
                throw new IOException("mosquitto exited with " + p.exitValue() + "; see " + dir);
            }
            try (Socket s = new Socket()) {
                s.connect(new InetSocketAddress(InetAddress.getLoopbackAddress(), port), 200);
                return m;
            } catch (IOException notYet) {
                Thread.sleep(20);
            }
        }
        m.close();
        throw new IOException("mosquitto did not listen on " + port + " within 10 s");
    }

    int port() {
        return port;
    }

    /** The broker's process id, for CPU accounting in the benchmark. */
    long pid() {
        return process.descendants().findFirst().map(ProcessHandle::pid).orElse(process.pid());
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    @Override
    public void close() throws InterruptedException {
        process.descendants().forEach(ProcessHandle::destroy);
        process.destroy();
        if (!process.waitFor(5, TimeUnit.SECONDS)) {
            process.descendants().forEach(ProcessHandle::destroyForcibly);
            process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        }
    }
}
