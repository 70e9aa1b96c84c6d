package org.glovearm.client.link.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.glovearm.client.link.LogCapture;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Two live clients under one name (two follow Pis left at the default follow.name): the server
 * gives the name to the newer connection and closes the older one. The older must say so and stay
 * off, not reconnect and throw the newer one off in turn, the two taking turns for ever (each
 * arm then without commands half the time, going to its safe pose), with a line per turn.
 */
@Timeout(60)
class NameTakenOverTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final Tokens tokens = Tokens.generate(new SecureRandom());

    @TempDir
    Path dir;

    private GloveServer start() throws Exception {
        return GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(5);
        }
    }

    @Test
    void aSecondArmUnderTheSameNameTakesItAndTheFirstStaysOff() throws Exception {
        try (GloveServer server = start(); LogCapture log = new LogCapture()) {
            ServerEndpoint same = ServerEndpoint.plain("127.0.0.1", server.port(), "arm", tokens.of(Role.ARM));
            try (ServerFeed first = ServerFeed.arm(same, "glove", new ServerLinkTest.CapturingArm(), FAST)) {
                await(first::isConnected, "the first arm connected");
                try (ServerFeed second = ServerFeed.arm(same, "glove", new ServerLinkTest.CapturingArm(), FAST)) {
                    await(() -> !log.linesContaining("took this one's place").isEmpty(), "the first arm says why it is off");
                    assertTakenOver(log.linesContaining("took this one's place"), "arm");
                    // Many back-off periods (20..200 ms): the first would have thrown the second off by now.
                    Thread.sleep(1_000);
                    assertFalse(first.isConnected(), "the first arm stayed off");
                    assertTrue(second.isConnected());
                    assertEquals(0, second.reconnects(), "the second arm kept its connection");
                }
            }
        }
    }

    @Test
    void aSecondGloveUnderTheSameNameTakesItAndTheFirstStaysOff() throws Exception {
        try (GloveServer server = start(); LogCapture log = new LogCapture()) {
            ServerEndpoint same = ServerEndpoint.plain("127.0.0.1", server.port(), "glove", tokens.of(Role.SOURCE));
            try (ServerLink first = new ServerLink(same, FAST)) {
                await(first::isConnected, "the first glove connected");
                try (ServerLink second = new ServerLink(same, FAST)) {
                    await(() -> !log.linesContaining("took this one's place").isEmpty(), "the first glove says why it is off");
                    assertTakenOver(log.linesContaining("took this one's place"), "source");
                    Thread.sleep(1_000);
                    assertFalse(first.isConnected(), "the first glove stayed off");
                    assertTrue(second.isConnected());
                    assertEquals(0, second.stats().reconnects(), "the second glove kept its connection");
                }
            }
        }
    }

    private static void assertTakenOver(List<String> lines, String role) {
        assertEquals(1, lines.size(), lines.toString());
        String line = lines.get(0);
        assertTrue(line.contains("ERROR") && line.contains("error:13") && line.contains("runs as " + role)
                && line.contains("not reconnecting") && line.contains("--name"), line);
    }
}
