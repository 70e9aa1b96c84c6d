// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import org.glovearm.client.app.LatencyRecorder;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * What the capture loop pays in SEND for the server link on plain TCP: {@code submit} into a
 * live link to the real server on loopback, with the latency recorder's write hook as in the
 * client. On a connected idle link submit hands the bytes to the kernel itself, so its time is
 * also "command ready to bytes written" without the frame's own processing. Submits are paced
 * 0.2 ms apart (outside the measured time) so the server keeps up, as it does at 30 fps; the
 * counters printed at the end show how many went the link thread's way. Run with
 * scripts/client-jmh.sh ServerLinkSubmitBench (docs/benchmarks.md).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgs = "-Xmx64m")
public class ServerLinkSubmitBench {
    private Path dir;
    private GloveServer server;
    private ServerLink link;
    private final ArmCommand[] commands = new ArmCommand[181];
    private int k;

    @Setup(Level.Trial)
    public void open() throws IOException, InterruptedException {
        dir = Files.createTempDirectory("glovearm-bench");
        Tokens tokens = Tokens.generate(new SecureRandom());
        server = GloveServer.start(ServerConfig.builder(dir).tokens(tokens)
                .announce(new PrintStream(new ByteArrayOutputStream())).build());
        LatencyRecorder recorder = new LatencyRecorder(Clock.SYSTEM);
        link = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1", tokens.of(Role.SOURCE))
                .withWrites(recorder.serverWrites("server")), ClientTiming.DEFAULT);
        for (int i = 0; i <= 180; i++) {
            commands[i] = new ArmCommand(i, 180 - i, 90);
        }
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!link.isConnected()) {
            if (System.nanoTime() > deadline) {
                throw new IOException("the link did not connect to the benchmark's server");
            }
            Thread.sleep(10);
        }
    }

    @Setup(Level.Invocation)
    public void pace() {
        LockSupport.parkNanos(200_000);
    }

    @Benchmark
    public void submit() {
        link.submit(commands[k]);
        k = k == 180 ? 0 : k + 1;
    }

    @TearDown(Level.Trial)
    public void close() throws IOException {
        System.out.println("server link: " + link.stats());
        link.close();
        server.close();
        try (var files = Files.walk(dir)) {
            files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        }
    }
}
