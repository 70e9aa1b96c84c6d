// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.glovearm.client.link.server.ServerLinkInlineTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client side against the real server on 127.0.0.1.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class ServerLinkTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final Tokens tokens = Tokens.generate(new SecureRandom());

    @TempDir
    Path dir;

    /** An arm that remembers what it was told. */
    static final class CapturingArm implements ArmLink {
        final List<ArmCommand> got = new CopyOnWriteArrayList<>();
        /** Every stop() and resume() call, in order: true for stop. */
        final List<Boolean> halts = new CopyOnWriteArrayList<>();

        @Override
        public void submit(ArmCommand command) {
            got.add(command);
        }

        @Override
        public void stop() {
            halts.add(true);
        }

        @Override
        public void resume() {
            halts.add(false);
        }

        @Override
        public boolean isIdle() {
            return true; // takes each command synchronously in submit
        }

        @Override
        public LinkStats stats() {
            return new LinkStats(got.size(), got.size(), 0, 0, 0, 0, 0);
        }

        @Override
        public void close() {
        }
    }

    private GloveServer start(int port) throws Exception {
        return quietServer(dir, tokens, port);
    }

    /** The real server on 127.0.0.1:{@code port} (0: any free port), its announcements dropped. */
    static GloveServer quietServer(Path dir, Tokens tokens, int port) throws Exception {
        return GloveServer.start(ServerConfig.builder(dir).port(port).tokens(tokens)
                .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
    }

    private ServerEndpoint endpoint(int port, String name, Role role) {
        return ServerEndpoint.plain("127.0.0.1", port, name, tokens.of(role));
    }

    @Test
    void gloveDrivesArmAndObserverThroughTheServer() throws Exception {
        CapturingArm arm = new CapturingArm();
        List<String> seen = new CopyOnWriteArrayList<>();
        try (GloveServer server = start(0);
             ServerFeed armFeed = ServerFeed.arm(endpoint(server.port(), "arm-1", Role.ARM), "glove-1", arm, FAST);
             ServerFeed observer = ServerFeed.observer(endpoint(server.port(), "phone", Role.OBSERVER),
                     (from, c) -> seen.add(from + " " + c), FAST);
             ServerLink glove = new ServerLink(endpoint(server.port(), "glove-1", Role.SOURCE), FAST)) {
            await(() -> armFeed.isConnected() && observer.isConnected() && glove.isConnected(), "connections");
            for (int i = 0; i <= 180; i += 20) {
                glove.submit(new ArmCommand(i, 90, 180 - i));
                int expected = i;
                await(() -> !arm.got.isEmpty() && arm.got.get(arm.got.size() - 1).xDeg() == expected, "command " + i);
            }
            assertEquals(new ArmCommand(180, 90, 0), arm.got.get(arm.got.size() - 1));
            await(() -> seen.contains("glove-1 (180,90,0)"), "observer");
            LinkStats s = glove.stats();
            assertEquals(10, s.submitted());
            assertEquals(s.submitted(), s.sent() + s.superseded());
            assertEquals(0, s.rejected());
        }
    }

    @Test
    void submitNeverBlocksWhileTheServerIsDownAndTheLatestArrivesAfterItComesUp() throws Exception {
        int port;
        try (ServerSocket probe = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            port = probe.getLocalPort();
        }
        CapturingArm arm = new CapturingArm();
        try (ServerLink glove = new ServerLink(endpoint(port, "glove-1", Role.SOURCE), FAST)) {
            long t0 = System.nanoTime();
            for (int i = 0; i < 10_000; i++) {
                glove.submit(new ArmCommand(i % 181, 1, 2));
            }
            long elapsedMs = (System.nanoTime() - t0) / 1_000_000;
            assertTrue(elapsedMs < 5_000, "10,000 submits with no server took " + elapsedMs + " ms");
            assertFalse(glove.isConnected());
            glove.submit(new ArmCommand(42, 42, 42));
            try (GloveServer server = start(port);
                 ServerFeed feed = ServerFeed.arm(endpoint(port, "arm-1", Role.ARM), "glove-1", arm, FAST)) {
                await(() -> arm.got.contains(new ArmCommand(42, 42, 42)), "latest command after server start");
                assertTrue(glove.stats().superseded() >= 9_999, glove.stats().toString());
            }
        }
    }

    @Test
    void bothSidesReconnectAfterTheServerRestartsAndTheArmCatchesUp() throws Exception {
        CapturingArm arm = new CapturingArm();
        GloveServer server = start(0);
        int port = server.port();
        try (ServerFeed feed = ServerFeed.arm(endpoint(port, "arm-1", Role.ARM), "glove-1", arm, FAST);
             ServerLink glove = new ServerLink(endpoint(port, "glove-1", Role.SOURCE), FAST)) {
            await(() -> feed.isConnected() && glove.isConnected(), "first connections");
            glove.submit(new ArmCommand(1, 1, 1));
            await(() -> arm.got.contains(new ArmCommand(1, 1, 1)), "first command");
            server.close();
            await(() -> !feed.isConnected(), "feed notices the server is gone");
            glove.submit(new ArmCommand(2, 2, 2));
            server = start(port);
            await(() -> arm.got.contains(new ArmCommand(2, 2, 2)), "command after restart");
            assertTrue(feed.reconnects() >= 1);
            assertTrue(glove.stats().reconnects() >= 1, glove.stats().toString());
        } finally {
            server.close();
        }
    }

    /**
     * A server that answers every hello with {@code reply} and closes: the back-off waits the
     * link takes over its first eight attempts, on a clock that moves only when the link sleeps on
     * it (no real waiting, so no count that depends on the machine's load). FAST waits 20 ms,
     * doubling to 200 ms; a back-off that did not grow, or that every session however short
     * reset, would wait 20 ms each time.
     */
    private static List<Long> backoffsOverEightAttempts(String reply) throws Exception {
        List<String> hellos = new CopyOnWriteArrayList<>();
        FakeClock clock = new FakeClock();
        try (ServerSocket scripted = new ServerSocket(0, 50, InetAddress.getLoopbackAddress())) {
            Thread server = new Thread(() -> {
                while (!scripted.isClosed()) {
                    try (Socket s = scripted.accept()) {
                        hellos.add(String.valueOf(new BufferedReader(new InputStreamReader(s.getInputStream(),
                                StandardCharsets.US_ASCII)).readLine()));
                        s.getOutputStream().write((reply + "\n").getBytes(StandardCharsets.US_ASCII));
                    } catch (IOException closed) {
                        return;
                    }
                }
            }, "scripted-server");
            server.setDaemon(true);
            server.start();
            try (ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", scripted.getLocalPort(),
                    "glove-1", "a-token"), FAST, clock)) {
                glove.submit(new ArmCommand(1, 2, 3));
                ServerLinkInlineTest.await(() -> hellos.size() >= 8, "eight attempts");
            }
        }
        // Only the first eight were read before close(): an attempt under way when the link closes
        // may connect and hang up before its hello (a null line), which is the close, not a retry.
        assertTrue(hellos.subList(0, 8).stream().allMatch(l -> l.startsWith("hello ")), hellos.toString());
        List<Long> sleeps = clock.sleepsMs();
        assertTrue(sleeps.size() >= 7, sleeps.toString());
        return sleeps.subList(0, 7);
    }

    @Test
    void aRefusedTokenIsRetriedWithAGrowingBackoff() throws Exception {
        assertEquals(List.of(20L, 40L, 80L, 160L, 200L, 200L, 200L), backoffsOverEightAttempts("error:12 token refused"));
    }

    @Test
    void aServerThatWelcomesThenClosesAtOnceIsRetriedWithAGrowingBackoff() throws Exception {
        assertEquals(List.of(20L, 40L, 80L, 160L, 200L, 200L, 200L),
                backoffsOverEightAttempts("welcome v=1 name=glove-1 role=source idle_ms=60000"));
    }

    @Test
    void aRefusedTokenGetsNoSessionFromTheServerAndNothingIsSent() throws Exception {
        try (GloveServer server = start(0);
             ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1",
                     tokens.of(Role.OBSERVER)), FAST)) {
            glove.submit(new ArmCommand(1, 2, 3));
            Thread.sleep(300);
            assertFalse(glove.isConnected());
            assertEquals(0, glove.stats().sent());
            assertTrue(server.status().isEmpty());
        }
    }

    @Test
    void controllerCanRetargetAnArmFeed() throws Exception {
        CapturingArm arm = new CapturingArm();
        try (GloveServer server = start(0);
             ServerFeed feed = ServerFeed.arm(endpoint(server.port(), "arm-1", Role.ARM), "glove-1", arm, FAST);
             ServerLink g1 = new ServerLink(endpoint(server.port(), "glove-1", Role.SOURCE), FAST);
             ServerLink g2 = new ServerLink(endpoint(server.port(), "glove-2", Role.SOURCE), FAST)) {
            await(() -> feed.isConnected() && g1.isConnected() && g2.isConnected(), "connections");
            feed.follow("glove-2");
            await(() -> server.status().stream().anyMatch(r -> r.name().equals("arm-1") && r.follow().equals("glove-2")),
                    "follow applied");
            g1.submit(new ArmCommand(1, 1, 1));
            g2.submit(new ArmCommand(2, 2, 2));
            await(() -> arm.got.contains(new ArmCommand(2, 2, 2)), "glove-2's command");
            assertFalse(arm.got.contains(new ArmCommand(1, 1, 1)));
        }
    }

    @Test
    void aSourceLinkHasNothingToStopAndKeepsPublishing() throws Exception {
        CapturingArm arm = new CapturingArm();
        try (GloveServer server = start(0);
             ServerFeed feed = ServerFeed.arm(endpoint(server.port(), "arm-1", Role.ARM), "glove-1", arm, FAST);
             ServerLink glove = new ServerLink(endpoint(server.port(), "glove-1", Role.SOURCE), FAST)) {
            await(() -> feed.isConnected() && glove.isConnected(), "connections");
            glove.stop();
            glove.submit(new ArmCommand(3, 2, 1));
            await(() -> arm.got.contains(new ArmCommand(3, 2, 1)), "published after stop()");
            glove.resume();
            glove.submit(new ArmCommand(4, 5, 6));
            await(() -> arm.got.contains(new ArmCommand(4, 5, 6)), "published after resume()");
            assertEquals(List.of(), arm.halts, "a source's stop() reaches no arm");
            assertEquals(2, glove.stats().sent());
        }
    }
}
