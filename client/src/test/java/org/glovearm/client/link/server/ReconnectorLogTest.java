// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.ConnectException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.UnknownHostException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * What a user reads when the server link cannot get through: a wrong port or a wrong token must be
 * a plain warning saying what to check (once per outage and reason, {@code Outage}), not silence
 * (a camera run never ends to show its summary). ConsoleLog writes to whatever System.err is at the time, so the log is captured.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(30)
class ReconnectorLogTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();
    private PrintStream oldErr;

    @TempDir
    Path dir;

    @BeforeEach
    void captureLog() {
        oldErr = System.err;
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @AfterEach
    void restoreLog() {
        System.setErr(oldErr);
    }

    private String awaitLog(String expected) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!log().contains(expected)) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("no '" + expected + "' in the log:\n" + log());
            }
            Thread.sleep(10);
        }
        return log();
    }

    private String log() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void aPortNobodyListensOnIsSaidWithWhatToCheck() throws Exception {
        int port;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        try (ServerLink link = new ServerLink(ServerEndpoint.plain("127.0.0.1", port, "glove", "t"), FAST)) {
            String log = awaitLog("retrying in");
            assertTrue(log.contains("server glove@127.0.0.1:" + port + ": cannot connect: nothing listens on 127.0.0.1:" + port
                    + " (is glovearm-server running there"), log);
        }
    }

    @Test
    void aWrongTokenSaysWhichTokenToSet() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
             ServerLink link = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove",
                     tokens.of(Role.OBSERVER)), FAST)) {
            String log = awaitLog("retrying in");
            assertTrue(log.contains("the server refused: error:12"), log);
            assertTrue(log.contains("(set server.token, or --token, to the source= line of the server's"
                    + " tokens.properties)"), log);
            assertTrue(!log.contains("connected"), log);
        }
    }

    @Test
    void aGoodConnectionIsSaidOnce() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
             ServerLink link = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove",
                     tokens.of(Role.SOURCE)), FAST)) {
            awaitLog("server glove@127.0.0.1:" + server.port() + ": connected as source");
            assertTrue(!log().contains("retrying"), log());
        }
    }

    @Test
    void failuresInPlainWords() {
        ServerEndpoint e = ServerEndpoint.plain("pc.local", 7077, "glove", "t");
        assertEquals("unknown host pc.local (check server.host)",
                Reconnector.failure(new UnknownHostException("pc.local"), e));
        assertTrue(Reconnector.failure(new ConnectException("Connection refused"), e)
                .startsWith("nothing listens on pc.local:7077"));
        assertEquals("Broken pipe", Reconnector.failure(new java.io.IOException("Broken pipe"), e));
        assertTrue(Reconnector.advice(NetError.NAME_IN_USE, Role.SOURCE).contains("--name"));
        assertEquals("", Reconnector.advice(NetError.SERVER_FULL, Role.SOURCE));
    }
}
