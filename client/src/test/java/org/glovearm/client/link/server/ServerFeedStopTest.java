// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A controller's {@code stop ARM} end to end on the arm side: the real server, an arm client
 * ({@link ServerFeed}) driving a {@link SerialArmLink} to the Java twin of the firmware, and a
 * glove that keeps publishing throughout.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class ServerFeedStopTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    private final Tokens tokens = Tokens.generate(new SecureRandom());

    @TempDir
    Path dir;

    private ServerEndpoint endpoint(int port, String name, Role role) {
        return ServerEndpoint.plain("127.0.0.1", port, name, tokens.of(role));
    }

    static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(5);
        }
    }

    private static void expectOk(ServerConnection controller, String line) throws Exception {
        controller.send(line);
        ServerMessage reply = controller.read();
        assertEquals(new ServerMessage.Ok(line.split(" ")[0], line.split(" ")[1]), reply, line);
    }

    @Test
    void stopHoldsTheArmWhileTheGloveKeepsPublishingAndResumeFollowsAgain() throws Exception {
        SimulatedArmTwin board = new SimulatedArmTwin();
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).tokens(tokens)
                     .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
             SerialArmLink link = new SerialArmLink(board, new SerialArmLink.Timing(200, 10, 80));
             ServerFeed feed = ServerFeed.arm(endpoint(server.port(), "arm-1", Role.ARM), "glove-1", link, FAST);
             ServerLink glove = new ServerLink(endpoint(server.port(), "glove-1", Role.SOURCE), FAST);
             ServerConnection controller = ServerConnection.open(endpoint(server.port(), "panel", Role.CONTROLLER),
                     Role.CONTROLLER, null, 2_000)) {
            await(() -> feed.isConnected() && glove.isConnected(), "connections");
            ArmCommand before = new ArmCommand(30, 60, 90);
            glove.submit(before);
            await(() -> before.equals(board.arm().pose()), "the arm follows the glove");

            expectOk(controller, "stop arm-1");
            await(link::isStopped, "the arm client was told to stop");
            assertEquals(SimulatedArm.State.STOP, board.arm().state());
            long sentAtStop = link.stats().sent();
            for (int i = 0; i < 20; i++) { // the glove goes on moving
                glove.submit(new ArmCommand(100 + i, 100, 100));
                Thread.sleep(10);
            }
            await(() -> glove.isIdle() && glove.stats().sent() >= 2, "the glove published");
            Thread.sleep(200); // what the server would still route has had time to arrive
            assertEquals(before, board.arm().pose(), "the arm held where it stopped");
            assertEquals(sentAtStop, link.stats().sent(), "the arm client wrote nothing to the board");
            assertEquals(0, board.arm().errors(), "so the board refused nothing");
            assertTrue(server.status().stream().anyMatch(r -> r.name().equals("arm-1") && r.stopped()));

            expectOk(controller, "resume arm-1");
            await(() -> !link.isStopped(), "the arm client was told to resume");
            await(() -> new ArmCommand(119, 100, 100).equals(board.arm().pose()),
                    "the resumed arm catches up with the glove's latest");
            glove.submit(new ArmCommand(5, 6, 7));
            await(() -> new ArmCommand(5, 6, 7).equals(board.arm().pose()), "and follows it again");
            assertEquals(SimulatedArm.State.RUN, board.arm().state());
            List<SimulatedArm.Received> got = board.arm().received();
            assertTrue(got.stream().noneMatch(r -> r.command().xDeg() >= 100 && r.command().xDeg() < 119),
                    "no pose published during the stop reached the board: " + got);
        }
    }
}
