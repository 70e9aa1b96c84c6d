// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.EmulatedFirmwareTest.TOLERANCE_US;
import static org.glovearm.client.link.EmulatedFirmwareTest.expectedUs;
import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.FileOutputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.time.Duration;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerFeed;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client's {@link SerialArmLink} (jSerialComm) driving the real firmware in simavr: pulse
 * widths measured in emulated time, the board resetting under the link, the emulator killed and
 * started again, and a reply timeout resynchronising.
 *
 * <p>Real time on purpose: the firmware runs in simavr, a process of its own, behind a real pty.
 */
class EmulatedArmLinkTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(500, 10, 80);
    /**
     * For the tests that count timeouts as failures: a reply timeout far beyond the line's own
     * time, so that a host starving the emulator for half a second (a loaded CI machine) is not
     * taken for a lost reply.
     */
    private static final SerialArmLink.Timing PATIENT = new SerialArmLink.Timing(3_000, 10, 80);
    private static final Duration WAIT = Duration.ofSeconds(5);

    @TempDir
    Path dir;

    /** Stores settings the way a user would, then saves them to the EEPROM file (clean stop). */
    private void configure(String... settings) throws Exception {
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10);
             BoardConsole console = new BoardConsole(board.link())) {
            for (String s : settings) {
                assertEquals("ok", console.command(s), s);
            }
        }
    }

    private static void awaitPose(EmulatedBoard board, ArmCommand pose) throws InterruptedException {
        int[] deg = {pose.xDeg(), pose.yDeg(), pose.zDeg(), 90, 90};
        for (int ch = 0; ch < deg.length; ch++) {
            board.awaitWidth(ch, expectedUs(deg[ch]), TOLERANCE_US, WAIT);
        }
    }

    @Test
    void commandsThroughTheLinkGiveTheExpectedPulseWidths() throws Exception {
        configure("$0=0", "$2=1000");
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), PATIENT)) {
            ArmCommand[] sequence = {new ArmCommand(90, 90, 90), new ArmCommand(0, 180, 45),
                new ArmCommand(180, 0, 135), new ArmCommand(17, 93, 166)};
            for (int i = 0; i < sequence.length; i++) {
                link.submit(sequence[i]);
                long want = i + 1;
                await("ack " + want, () -> link.stats().acknowledged() == want);
                awaitPose(board, sequence[i]);
            }
            assertEquals(0, link.stats().rejected());
            assertEquals(0, link.stats().timeouts());
        }
    }

    @Test
    void aBoardResetUnderTheLinkGetsTheLastPoseBack() throws Exception {
        configure("$0=0");
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), FAST)) {
            // The power-up banner waits in the pty (the harness holds it open) until the link reads it.
            await("power-up banner", () -> link.boardResets() == 1);
            ArmCommand pose = new ArmCommand(10, 20, 30);
            link.submit(pose);
            await("ack", () -> link.stats().acknowledged() == 1);
            awaitPose(board, pose);
            long mark = board.mark();
            try (OutputStream wire = new FileOutputStream(board.link().toFile())) {
                wire.write(0x18); // ctrl-x from another writer: the board resets behind the link's back
            }
            await("banner seen", () -> link.boardResets() == 2);
            await("pose resent", () -> link.stats().acknowledged() == 2);
            assertEquals(2, link.stats().sent(), "resent without a new submit");
            awaitPose(board, pose);
            assertTrue(board.pulsesSince(mark).stream().anyMatch(p -> p.widthUs() == 0),
                    "the reset stopped the pulses before the resend");
        }
    }

    @Test
    void theLinkSurvivesTheEmulatorBeingKilledAndStartedAgain() throws Exception {
        configure("$0=0", "$2=1000");
        Path link = dir.resolve("arm");
        EmulatedBoard board = new EmulatedBoard(link, dir.resolve("eeprom.bin"), 10);
        try (SerialArmLink armLink = new SerialArmLink(new SerialPortOpener(link.toString(), 9600), FAST)) {
            armLink.submit(new ArmCommand(30, 60, 120));
            await("ack before the kill", () -> armLink.stats().acknowledged() == 1);
            board.kill();
            long worstSubmitNs = 0;
            for (int i = 0; i < 30; i++) { // the camera loop keeps going while the board is gone
                long t0 = System.nanoTime();
                armLink.submit(new ArmCommand(40, 50, 60 + i));
                worstSubmitNs = Math.max(worstSubmitNs, System.nanoTime() - t0);
                Thread.sleep(10);
            }
            // A submit that waited on the gone device would take the 500 ms reply timeout or more;
            // the bound sits well below that and well above a loaded machine's scheduling delays.
            assertTrue(worstSubmitNs < 250_000_000, "a submit took " + worstSubmitNs / 1_000_000 + " ms");
            board = new EmulatedBoard(link, dir.resolve("eeprom.bin"), 10);
            EmulatedBoard restarted = board;
            await("reconnected", () -> armLink.stats().reconnects() >= 1);
            awaitPose(restarted, new ArmCommand(40, 50, 89));
            armLink.submit(new ArmCommand(1, 2, 3));
            awaitPose(restarted, new ArmCommand(1, 2, 3));
        } finally {
            board.close();
        }
    }

    /**
     * What a user reads while the board is unplugged: one line that it is gone (one more when the
     * reason changes, from the device vanishing to the port not being there), one when it is back;
     * not one per attempt to open it, which would be one every two seconds for as long as it is out.
     */
    @Test
    void anUnpluggedBoardIsOneLineDownAndOneLineBackNotOneLinePerAttempt() throws Exception {
        Path link = dir.resolve("arm");
        EmulatedBoard board = new EmulatedBoard(link, dir.resolve("eeprom.bin"), 10);
        try (LogCapture log = new LogCapture();
             SerialArmLink armLink = new SerialArmLink(new SerialPortOpener(link.toString(), 9600), FAST)) {
            armLink.submit(new ArmCommand(30, 60, 120));
            await("ack before the kill", () -> armLink.stats().acknowledged() == 1);
            board.kill();
            await("the link sees the board gone", () -> !armLink.isConnected());
            Thread.sleep(1_000); // FAST waits 10 ms doubling to 80 ms: a dozen failed opens
            board = new EmulatedBoard(link, dir.resolve("eeprom.bin"), 10);
            await("it says the board is back", () -> log.linesContaining(" again").size() == 1);
            List<String> lines = log.linesContaining(link.toString());
            assertTrue(lines.get(0).contains("arm link open on"), lines.toString());
            assertTrue(lines.get(lines.size() - 1).contains("open on " + link + " again"), lines.toString());
            // A warning per new reason: the device vanishing, the port not there, the port there
            // but not yet openable while the emulator comes up. Never the same one twice.
            List<String> warnings = lines.stream().filter(l -> l.contains(": warning: ")).toList();
            assertTrue(!warnings.isEmpty() && warnings.size() <= 3, warnings.size() + " warnings for one outage: " + lines);
            assertEquals(warnings.size(), warnings.stream().map(EmulatedArmLinkTest::reason).distinct().count(),
                    "a reason repeated: " + warnings);
        } finally {
            board.close();
        }
    }

    /** A warning's reason: what the link says between the port's name and its retry plan. */
    private static String reason(String warning) {
        return warning.substring(0, warning.indexOf("; retrying"));
    }

    @Test
    void aReplyTimeoutResynchronisesSoLateRepliesAreNeverMistaken() throws Exception {
        configure("$0=0", "$2=1000");
        // At real speed a 14-byte line alone takes 16 ms and its reply 3.4 ms more (the harness
        // catches up at most 2 ms after a host stall): an 8 ms reply timeout expires on every
        // command, and every reply arrives late.
        SerialArmLink.Timing impatient = new SerialArmLink.Timing(8, 10, 80);
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), impatient)) {
            // Read first: a banner read after the first command makes the link resend it, one
            // more line to time out.
            await("power-up banner", () -> link.boardResets() == 1);
            for (int i = 0; i < 8; i++) {
                link.submit(new ArmCommand(100 + i, 100, 100));
                long want = i + 1;
                await("command " + want + " sent and timed out", () -> link.stats().timeouts() == want);
            }
            awaitPose(board, new ArmCommand(107, 100, 100));
            LinkStats s = link.stats();
            assertEquals(0, s.acknowledged(), "a late ok was taken for a later command");
            assertEquals(0, s.rejected());
            assertEquals(0, s.reconnects(), "every resynchronisation succeeded");
        }
    }

    /** A 14-byte line, the longest: every angle has three digits. */
    private static ArmCommand longest(Random random) {
        return new ArmCommand(100 + random.nextInt(81), 100 + random.nextInt(81), 100 + random.nextInt(81));
    }

    @Test
    void burstsAtThirtyPerSecondAndFlatOutNeverOverflowTheBoardsReceiveBuffer() throws Exception {
        configure("$0=0", "$2=1000");
        // At real speed the emulated line carries 873 bytes/s: a host writing past its window
        // would overflow the board's 128-byte ring within a burst, answered error:7.
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600),
                     PATIENT)) {
            // The power-up banner waits in the pty: read before the burst, it cannot make the link
            // forget lines the board did receive (a real board's reset loses them).
            await("power-up banner", () -> link.boardResets() == 1);
            Random random = new Random(7);
            ArmCommand last = null;
            for (int i = 0; i < 30; i++) { // one second at the camera's rate
                last = longest(random);
                link.submit(last);
                Thread.sleep(33);
            }
            await("the 30/s burst answered", link::isIdle);
            awaitPose(board, last);
            long flatOutEndNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(1);
            while (System.nanoTime() < flatOutEndNs) { // a new command every ~50 us, far beyond the line
                last = longest(random);
                link.submit(last);
                LockSupport.parkNanos(50_000);
            }
            await("the flat-out burst answered", link::isIdle);
            awaitPose(board, last);
            LinkStats s = link.stats();
            assertEquals(0, s.rejected(), "no error:7 (receive overflow), nor any other refusal");
            assertEquals(s.sent(), s.acknowledged(), "every line written was answered ok");
            assertEquals(0, s.timeouts());
            assertEquals(0, link.strayReplies());
            assertTrue(s.superseded() > 0, "the flat-out burst outran the line: " + s);
        }
    }

    /** A controller's line, written and answered over a plain socket (the protocol as a panel speaks it). */
    private static String control(BufferedReader in, OutputStream out, String line) throws Exception {
        out.write((line + "\n").getBytes(StandardCharsets.US_ASCII));
        out.flush();
        return in.readLine();
    }

    @Test
    void aControllersStopHoldsThePulsesWhileTheGloveKeepsPublishing() throws Exception {
        configure("$0=0", "$2=1000");
        Tokens tokens = Tokens.generate(new SecureRandom());
        ClientTiming timing = new ClientTiming(2_000, 20, 200);
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir.resolve("server")).tokens(tokens)
                     .announce(new PrintStream(new ByteArrayOutputStream())).closeGraceMs(300).build());
             EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), FAST);
             ServerFeed feed = ServerFeed.arm(ServerEndpoint.plain("127.0.0.1", server.port(), "arm-1",
                     tokens.of(Role.ARM)), "glove-1", link, timing);
             ServerLink glove = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1",
                     tokens.of(Role.SOURCE)), timing);
             Socket panel = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
            panel.setSoTimeout(5_000);
            BufferedReader in = new BufferedReader(new InputStreamReader(panel.getInputStream(), StandardCharsets.US_ASCII));
            OutputStream out = panel.getOutputStream();
            String welcome = control(in, out, "hello v=1 role=controller name=panel token=" + tokens.of(Role.CONTROLLER));
            assertTrue(welcome.startsWith("welcome "), welcome);
            await("connections", () -> feed.isConnected() && glove.isConnected());
            ArmCommand held = new ArmCommand(40, 80, 120);
            glove.submit(held);
            awaitPose(board, held);

            assertEquals("ok stop arm-1", control(in, out, "stop arm-1"));
            await("the arm client stopped its link", link::isStopped);
            long mark = board.mark();
            long publishedBefore = glove.stats().sent();
            for (int i = 0; i < 20; i++) { // the glove goes on, far from the held pose
                glove.submit(new ArmCommand(150 - i, 10 + i, 20));
                Thread.sleep(20);
            }
            await("the glove published through the stop", () -> glove.isIdle() && glove.stats().sent() > publishedBefore + 5);
            Thread.sleep(300); // emulated 3 s at speed 10: any routed pose would have moved a servo by now
            double[] heldUs = {expectedUs(40), expectedUs(80), expectedUs(120)};
            List<EmulatedBoard.Pulse> moved = board.pulsesAwayFrom(mark, heldUs, TOLERANCE_US);
            assertTrue(moved.isEmpty(), "the pulses held at the stopped pose: " + moved);
            for (int ch = 0; ch < 3; ch++) {
                assertEquals(heldUs[ch], board.widthUs(ch), TOLERANCE_US, "channel " + ch);
            }

            assertEquals("ok resume arm-1", control(in, out, "resume arm-1"));
            awaitPose(board, new ArmCommand(131, 29, 20)); // the resumed arm catches up with the glove
            assertEquals(0, link.stats().rejected(), "the board refused nothing: no line reached it while stopped");
        }
    }
}
