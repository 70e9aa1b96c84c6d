package org.glovearm.client.link;

import static org.glovearm.client.link.EmulatedFirmwareTest.TOLERANCE_US;
import static org.glovearm.client.link.EmulatedFirmwareTest.expectedUs;
import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.FileOutputStream;
import java.io.OutputStream;
import java.nio.file.Path;
import java.time.Duration;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client's {@link SerialArmLink} (jSerialComm) driving the real firmware in simavr: pulse
 * widths measured in emulated time, the board resetting under the link, the emulator killed and
 * started again, and a reply timeout resynchronising.
 */
class EmulatedArmLinkTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(500, 10, 80);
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
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), FAST)) {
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
            assertTrue(worstSubmitNs < 50_000_000, "a submit took " + worstSubmitNs / 1_000_000 + " ms");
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

    @Test
    void aReplyTimeoutResynchronisesSoLateRepliesAreNeverMistaken() throws Exception {
        configure("$0=0", "$2=1000");
        // At real speed a 14-byte line alone takes 16 ms and its reply 3.4 ms more (the harness
        // catches up at most 2 ms after a host stall): an 8 ms reply timeout expires on every
        // command, and every reply arrives late.
        SerialArmLink.Timing impatient = new SerialArmLink.Timing(8, 10, 80);
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), impatient)) {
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
}
