// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.glovearm.client.link.server.ServerLinkInlineTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.List;
import org.glovearm.client.link.LogCapture;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Two live clients under one name (two follow Pis left at the default follow.name): the server
 * gives the name to the newer connection and closes the older one. They must settle, one on and
 * one saying why it stays off, not take turns throwing each other off for ever (each arm then
 * without commands half the time, going to its safe pose), with lines per turn. A client replaced
 * once by a passing hello (doctor's check) comes back.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class NameTakenOverTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final Tokens tokens = Tokens.generate(new SecureRandom());

    @TempDir
    Path dir;

    private GloveServer start() throws Exception {
        return ServerLinkTest.quietServer(dir, tokens, 0);
    }

    @Test
    void twoArmsUnderOneNameSettleWithOneOnAndOneOff() throws Exception {
        try (GloveServer server = start(); LogCapture log = new LogCapture()) {
            ServerEndpoint same = ServerEndpoint.plain("127.0.0.1", server.port(), "arm", tokens.of(Role.ARM));
            try (ServerFeed first = ServerFeed.arm(same, "glove", new ServerLinkTest.CapturingArm(), FAST)) {
                await(first::isConnected, "the first arm connected");
                try (ServerFeed second = ServerFeed.arm(same, "glove", new ServerLinkTest.CapturingArm(), FAST)) {
                    await(() -> !log.linesContaining("not reconnecting").isEmpty(), "one arm says why it stays off");
                    assertStaysOff(log.linesContaining("not reconnecting"), "arm");
                    await(() -> first.isConnected() != second.isConnected(), "one arm on, the other off");
                    // No waiting to see whether they take turns: the one off has ended its loop for
                    // good, so it cannot throw the other off again.
                    await(() -> first.gaveUp() || second.gaveUp(), "the one off stopped reconnecting");
                    assertTrue(first.gaveUp() != second.gaveUp(), "only one gave up");
                    // The other took the name just now; its link may be a moment from taking the connection up.
                    await(() -> first.isConnected() == second.gaveUp(), "the one that did not give up is on");
                    assertFalse(first.gaveUp() ? first.isConnected() : second.isConnected(), "the one that gave up is off");
                }
            }
        }
    }

    @Test
    void twoGlovesUnderOneNameSettleWithOneOnAndOneOff() throws Exception {
        try (GloveServer server = start(); LogCapture log = new LogCapture()) {
            ServerEndpoint same = ServerEndpoint.plain("127.0.0.1", server.port(), "glove", tokens.of(Role.SOURCE));
            try (ServerLink first = new ServerLink(same, FAST)) {
                await(first::isConnected, "the first glove connected");
                try (ServerLink second = new ServerLink(same, FAST)) {
                    await(() -> !log.linesContaining("not reconnecting").isEmpty(), "one glove says why it stays off");
                    assertStaysOff(log.linesContaining("not reconnecting"), "source");
                    await(() -> first.isConnected() != second.isConnected(), "one glove on, the other off");
                    await(() -> first.gaveUp() || second.gaveUp(), "the one off stopped reconnecting");
                    assertTrue(first.gaveUp() != second.gaveUp(), "only one gave up");
                    // The other took the name just now; its link may be a moment from taking the connection up.
                    await(() -> first.isConnected() == second.gaveUp(), "the one that did not give up is on");
                    assertFalse(first.gaveUp() ? first.isConnected() : second.isConnected(), "the one that gave up is off");
                }
            }
        }
    }

    /**
     * doctor's check says hello under the service's own name, which replaces the service's
     * connection for a moment: the service must come back, as it did before it learnt to stay off.
     */
    @Test
    void aGloveThatDoctorsCheckReplacedOnceComesBack() throws Exception {
        try (GloveServer server = start(); LogCapture log = new LogCapture()) {
            try (ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove",
                    tokens.of(Role.SOURCE)), FAST)) {
                await(glove::isConnected, "the glove connected");
                assertTrue(helloAndBye(server.port(), "hello v=1 role=source name=glove token=" + tokens.of(Role.SOURCE))
                        .startsWith("welcome "));
                await(() -> log.linesContaining("connected again as source").size() == 1, "the glove came back");
                // The line is logged as the connection is greeted, a moment before the link takes it up.
                await(glove::isConnected, "the glove's link took the new connection up");
                assertEquals(List.of(), log.linesContaining("not reconnecting"));
                assertTrue(log.linesContaining("connection lost: error:13 replaced by a new connection named glove"
                        + " (another client took this name").size() == 1, log.linesContaining("connection lost").toString());
            }
        }
    }

    /** What doctor's server check does: hello, the server's first line, bye. */
    private static String helloAndBye(int port, String hello) throws Exception {
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), port)) {
            s.setSoTimeout(10_000);
            s.getOutputStream().write((hello + "\n").getBytes(StandardCharsets.US_ASCII));
            String reply = new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII))
                    .readLine();
            s.getOutputStream().write("bye\n".getBytes(StandardCharsets.US_ASCII));
            return reply;
        }
    }

    private static void assertStaysOff(List<String> lines, String role) {
        assertEquals(1, lines.size(), lines.toString());
        String line = lines.get(0);
        assertTrue(line.startsWith("client: error: ") && line.contains("error:13") && line.contains("runs as " + role)
                && line.contains("--name"), line);
    }
}
