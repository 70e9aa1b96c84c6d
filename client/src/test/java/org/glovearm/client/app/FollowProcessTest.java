// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.glovearm.client.link.PtyPair;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code follow} as a user runs it, in a JVM of its own: a remote arm (the simulated board behind
 * a pty) follows a glove through the real server on loopback; a controller's stop halts the board
 * and its resume lets the arm follow again; SIGTERM ends it with its counters printed.
 */
@Timeout(90)
class FollowProcessTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);

    @TempDir
    Path dir;

    @Test
    void aRemoteArmFollowsTheGloveThroughTheServerAndHaltsOnAControllersStop() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        Path out = dir.resolve("follow.out");
        Process follow = null;
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                     .announce(new PrintStream(OutputStream.nullOutputStream())).build());
             PtyPair pty = new PtyPair(dir)) {
            SimulatedArm board = new SimulatedArm(System::currentTimeMillis);
            pty.serve(board);
            follow = startFollow(server, pty, tokens, out);
            try (ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1",
                    tokens.of(Role.SOURCE)), FAST)) {
                ArmCommand first = new ArmCommand(30, 60, 90);
                streamUntil(glove, first, () -> first.equals(board.pose()), out);

                try (Controller phone = new Controller(server.port(), tokens.of(Role.CONTROLLER))) {
                    phone.say("stop arm-1", "ok stop arm-1");
                    await(() -> board.state() == SimulatedArm.State.STOP, "the board stopped (real-time !)", out);
                    // Neither the server (it routes nothing to a stopped arm) nor the link (it
                    // drops commands while stopped) lets the glove move the halted arm.
                    for (int i = 0; i < 25; i++) {
                        glove.submit(new ArmCommand(120, 60, 90));
                        Thread.sleep(20);
                    }
                    Thread.sleep(300);
                    assertEquals(first, board.pose(), "a stopped arm stays where it stopped");

                    phone.say("resume arm-1", "ok resume arm-1");
                    ArmCommand next = new ArmCommand(120, 60, 90);
                    streamUntil(glove, next, () -> next.equals(board.pose()), out);
                    // A five-servo glove: this arm drives three servos (the default), so its board
                    // is sent the (x,y,z) of the line and its wrist and claw stay where they are.
                    ArmCommand five = new ArmCommand(100, 50, 80, 10, 170);
                    streamUntil(glove, five, () -> five.threeAngles().equals(board.pose()), out);
                }
            }
            assertEquals(0, board.errors(), "every line the board got was well formed");

            follow.destroy(); // SIGTERM, as systemd stops it
            assertTrue(follow.waitFor(10, TimeUnit.SECONDS), "stopped within 10 s (systemd's TimeoutStopSec)");
            String text = Files.readString(out, StandardCharsets.UTF_8);
            assertEquals(143, follow.exitValue(), "ended by SIGTERM, which systemd counts as a clean stop\n" + text);
            assertTrue(text.contains("client: following glove-1 through arm-1@127.0.0.1:"), text);
            assertTrue(text.matches("(?s).*client: server: received [1-9][0-9]*, errors 0.*"), text);
            assertTrue(text.contains("client: serial: submitted "), "counters printed on the way out\n" + text);
            // A stop is no outage: the port and the board were fine (issue #17, item 5).
            assertFalse(text.contains("retrying"), "no reconnect warning on a clean stop\n" + text);
            assertFalse(text.contains("vanished"), "the port was not lost\n" + text);
        } finally {
            if (follow != null) {
                follow.destroyForcibly();
            }
        }
    }

    /** follow --servos 5: the glove's five-angle line reaches the board as it was sent. */
    @Test
    void aFiveServoArmFollowsTheWholeLine() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        Path out = dir.resolve("follow5.out");
        Process follow = null;
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                     .announce(new PrintStream(OutputStream.nullOutputStream())).build());
             PtyPair pty = new PtyPair(dir)) {
            SimulatedArm board = new SimulatedArm(System::currentTimeMillis);
            pty.serve(board);
            follow = startFollow(server, pty, tokens, out, "--servos", "5");
            try (ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1",
                    tokens.of(Role.SOURCE)), FAST)) {
                ArmCommand five = new ArmCommand(30, 60, 90, 15, 165);
                streamUntil(glove, five, () -> five.equals(board.pose()), out);
                ArmCommand three = new ArmCommand(40, 70, 100); // leaves the wrist and the claw
                streamUntil(glove, three, () -> three.equals(board.pose()), out);
                assertEquals("<run|A:40,70,100,15,165|C:0>", statusOf(board));
            }
            assertEquals(0, board.errors(), "every line the board got was well formed");
        } finally {
            if (follow != null) {
                follow.destroyForcibly();
            }
        }
    }

    private static Process startFollow(GloveServer server, PtyPair pty, Tokens tokens, Path out, String... more)
            throws IOException {
        java.util.List<String> command = new java.util.ArrayList<>(java.util.List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx64m",
                "-cp", System.getProperty("java.class.path"), ClientMain.class.getName(), "follow",
                "--serial", pty.a.toString(), "--server", "127.0.0.1:" + server.port(),
                "--token", tokens.of(Role.ARM), "--name", "arm-1", "--source", "glove-1"));
        command.addAll(java.util.List.of(more));
        return new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(out.toFile()).start();
    }

    /** The board's status report, once its slew has reached the targets (180 deg/s: within 1 s). */
    private static String statusOf(SimulatedArm board) throws Exception {
        java.io.ByteArrayOutputStream replies = new java.io.ByteArrayOutputStream();
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(3);
        String status;
        do {
            Thread.sleep(50);
            replies.reset();
            board.receive(new byte[] {'?'}, 0, 1, replies);
            status = replies.toString(StandardCharsets.US_ASCII).trim();
        } while (!status.equals("<run|A:40,70,100,15,165|C:0>") && System.nanoTime() < deadlineNs);
        return status;
    }

    /** The glove sends {@code pose} every 20 ms (as a hand at rest) until {@code reached}. */
    private static void streamUntil(ServerLink glove, ArmCommand pose, BooleanSupplier reached, Path out)
            throws Exception {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (!reached.getAsBoolean()) {
            if (System.nanoTime() > deadlineNs) {
                throw new AssertionError("the arm never took " + pose + "; follow printed:\n" + Files.readString(out));
            }
            glove.submit(pose);
            Thread.sleep(20);
        }
    }

    private static void await(BooleanSupplier condition, String what, Path out) throws Exception {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadlineNs) {
                throw new AssertionError("timed out waiting for " + what + "; follow printed:\n" + Files.readString(out));
            }
            Thread.sleep(10);
        }
    }

    /** A controller on a raw socket, as the web page or a script is one. */
    private static final class Controller implements AutoCloseable {
        private final Socket socket;
        private final BufferedReader in;

        Controller(int port, String token) throws IOException {
            socket = new Socket(InetAddress.getLoopbackAddress(), port);
            socket.setSoTimeout(10_000);
            in = new BufferedReader(new InputStreamReader(socket.getInputStream(), StandardCharsets.US_ASCII));
            say("hello v=1 role=controller name=phone token=" + token, "welcome ");
        }

        /** Sends {@code line} and reads up to the reply that starts with {@code reply}. */
        void say(String line, String reply) throws IOException {
            socket.getOutputStream().write((line + "\n").getBytes(StandardCharsets.US_ASCII));
            for (String l = in.readLine(); ; l = in.readLine()) {
                assertTrue(l != null, "the server closed after '" + line + "'");
                assertTrue(!l.startsWith("error:"), "'" + line + "' was refused: " + l);
                if (l.startsWith(reply)) {
                    return;
                }
            }
        }

        @Override
        public void close() throws IOException {
            socket.close();
        }
    }
}
