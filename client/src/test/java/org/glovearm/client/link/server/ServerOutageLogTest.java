// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.glovearm.client.link.server.ServerLinkInlineTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.link.LogCapture;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * What a user reads in the log when the server goes away and comes back: the glove's
 * {@link ServerLink} and the arm's {@link ServerFeed} each say once that the connection was lost
 * (and once more when the reason changes, here to a refused connect), and once that it is back;
 * not a line per reconnection attempt, and not nothing at all.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class ServerOutageLogTest {
    /** 20 ms doubling to 200 ms: about ten failed attempts in the 1.5 s the server is away. */
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final Tokens tokens = Tokens.generate(new SecureRandom());

    @TempDir
    Path dir;

    private GloveServer start(int port) throws Exception {
        return ServerLinkTest.quietServer(dir, tokens, port);
    }

    @Test
    void aServerRestartIsOneLineDownAndOneLineBackNotOneLinePerAttempt() throws Exception {
        GloveServer server = start(0);
        int port = server.port();
        try (LogCapture log = new LogCapture();
             ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", port, "glove-1",
                     tokens.of(Role.SOURCE)), FAST);
             ServerFeed arm = ServerFeed.arm(ServerEndpoint.plain("127.0.0.1", port, "arm-1", tokens.of(Role.ARM)),
                     "glove-1", new ServerLinkTest.CapturingArm(), FAST)) {
            await(() -> glove.isConnected() && arm.isConnected(), "first connections");
            server.close();
            await(() -> !glove.isConnected() && !arm.isConnected(), "both see the server gone");
            Thread.sleep(1_500);
            server = start(port);
            await(() -> glove.isConnected() && arm.isConnected(), "both back");
            await(() -> log.linesContaining("connected again").size() == 2, "both say they are back");
            assertOneLineDownAndOneBack(log.linesContaining("glove-1@127.0.0.1:" + port), "source");
            assertOneLineDownAndOneBack(log.linesContaining("arm-1@127.0.0.1:" + port), "arm");
        } finally {
            server.close();
        }
    }

    private static void assertOneLineDownAndOneBack(List<String> lines, String role) {
        assertTrue(lines.get(0).contains("connected as " + role), lines.toString());
        assertTrue(lines.get(1).contains(": warning: ") && lines.get(1).contains("connection lost"), lines.toString());
        assertTrue(lines.get(lines.size() - 1).contains("connected again as " + role), lines.toString());
        // Between them only a new reason (the refused connects) may add a line, never a repeat:
        // about ten attempts failed.
        List<String> warnings = lines.stream().filter(l -> l.contains(": warning: ")).toList();
        assertTrue(warnings.size() <= 3, warnings.size() + " warnings for one outage: " + lines);
        assertEquals(warnings.size(), warnings.stream().map(ServerOutageLogTest::reason).distinct().count(),
                "a reason repeated: " + warnings);
        assertEquals(warnings.size() + 2, lines.size(), "connected, the warnings, connected again: " + lines);
    }

    private static String reason(String warning) {
        return warning.substring(0, warning.indexOf("; retrying"));
    }

    /**
     * A half-open connection: the server welcomed the glove, then went silent (frozen, or its
     * network gone without a reset), answering no ping. The log must say so, not name the closed
     * channel the sender trips over afterwards.
     */
    @Test
    void aServerThatGoesSilentIsNamedAsSilent() throws Exception {
        try (ServerSocket silent = new ServerSocket(0, 4, InetAddress.getLoopbackAddress());
             LogCapture log = new LogCapture()) {
            Thread server = new Thread(() -> welcomeThenSayNothing(silent), "silent-server");
            server.setDaemon(true);
            server.start();
            // idle_ms 300: pings every 100 ms, silent after two of them plus the 2 s connect timeout
            try (ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", silent.getLocalPort(),
                    "glove-1", "t"), FAST)) {
                await(() -> !log.linesContaining("connection lost").isEmpty(), "the link gives up on the server");
                List<String> lost = log.linesContaining("connection lost");
                assertTrue(lost.get(0).contains("server silent for 2200 ms"), lost.toString());
            }
        }
    }

    /** Accepts connections, answers each hello with a welcome, and then never sends or closes. */
    private static void welcomeThenSayNothing(ServerSocket listener) {
        List<Socket> held = new ArrayList<>();
        try {
            while (true) {
                Socket s = listener.accept();
                held.add(s);
                new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII)).readLine();
                s.getOutputStream().write("welcome v=1 name=glove-1 role=source idle_ms=300\n"
                        .getBytes(StandardCharsets.US_ASCII));
            }
        } catch (IOException closed) {
            // the test closed the listener
        }
    }
}
