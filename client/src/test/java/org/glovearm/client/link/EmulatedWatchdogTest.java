// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.EmulatedFirmwareTest.TOLERANCE_US;
import static org.glovearm.client.link.EmulatedFirmwareTest.expectedUs;
import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.FileOutputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The AVR hardware watchdog on the emulated chip: a main loop that stops (the fault-injection
 * build's {@code $HANG}) is reset within the watchdog period, and the board comes back as after
 * any reset: banner, no pulses until told.
 *
 * <p>Real time on purpose: the firmware runs in simavr, a process of its own, behind a real pty.
 */
class EmulatedWatchdogTest {
    @TempDir
    Path dir;

    @Test
    void aHungMainLoopIsResetByTheHardwareWatchdog() throws Exception {
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10, 2,
                EmulatedBoard.FIRMWARE_WITH_FAULTS);
             BoardConsole console = new BoardConsole(board.link())) {
            assertEquals("ok", console.command("$0=0"));
            assertEquals("ok", console.command("(45,90,135)"));
            int[] pose = {45, 90, 135, 90, 90};
            for (int ch = 0; ch < pose.length; ch++) {
                board.awaitWidth(ch, expectedUs(pose[ch]), TOLERANCE_US, Duration.ofSeconds(5));
            }
            console.drain();
            long mark = board.mark();
            long hungAtUs = board.lastEventUs();
            console.send("$HANG\n");
            assertEquals("glovearm 0.1.0 reset:watchdog", console.awaitLineStartingWith("glovearm", 3_000));
            // The harness reports a channel's silence 40 ms (emulated) after its last pulse, which
            // can be after the banner has arrived: wait for all five reports before looking.
            for (int ch = 0; ch < pose.length; ch++) {
                board.awaitWidth(ch, 0, 0, Duration.ofSeconds(3));
            }
            // While hung the pulse interrupt still runs, so the servos hold. The reset then stops
            // every channel; one pulse under way at that instant is cut short (the pins go
            // high-impedance at reset, docs/protocol.md).
            List<EmulatedBoard.Pulse> after = board.pulsesSince(mark);
            List<EmulatedBoard.Pulse> cut = after.stream().filter(p -> p.widthUs() != 0).toList();
            assertTrue(cut.size() <= 1 && cut.stream().allMatch(p -> p.widthUs() < expectedUs(pose[p.channel()])),
                    "pulses after the hang: " + after);
            List<EmulatedBoard.Pulse> stopped = after.stream().filter(p -> p.widthUs() == 0).toList();
            assertEquals(5, stopped.size(), "every channel stopped after the reset: " + after);
            long silentAtUs = stopped.get(0).tUs();
            // 500 ms watchdog period (plus the 40 ms the harness waits before reporting silence)
            assertTrue(silentAtUs - hungAtUs < 700_000, "reset after " + (silentAtUs - hungAtUs) + " us");
            assertEquals("ok", console.command("(45,90,135)")); // alive again
            board.awaitWidth(2, expectedUs(135), TOLERANCE_US, Duration.ofSeconds(5));
        }
    }

    /**
     * A board that hangs while the link streams: the line in flight gets no reply, the link
     * resynchronises with {@code ?}, and the watchdog resets the board in the middle of it (its
     * report never comes: the reset took the query). The banner must end the resynchronisation
     * and bring the pose back at once; waiting out the status timeout (20 s here, to tell the two
     * apart without timing anything) would leave the servos limp meanwhile.
     */
    @Test
    void aWatchdogResetDuringAResynchronisationGetsThePoseBackAtOnce() throws Exception {
        SerialArmLink.Timing timing = new SerialArmLink.Timing(100, 10, 80, 20_000);
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1, 2,
                EmulatedBoard.FIRMWARE_WITH_FAULTS);
             SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600), timing)) {
            await("power-up banner", () -> link.boardResets() == 1);
            link.submit(new ArmCommand(45, 90, 135));
            await("first pose acknowledged", () -> link.stats().acknowledged() == 1);
            board.awaitWidth(2, expectedUs(135), TOLERANCE_US, Duration.ofSeconds(5));
            try (OutputStream wire = new FileOutputStream(board.link().toFile())) {
                wire.write("$HANG\n".getBytes(StandardCharsets.US_ASCII)); // from another writer, as a fault
            }
            ArmCommand pose = new ArmCommand(30, 60, 120);
            link.submit(pose); // unanswered: the main loop hangs
            await("reply timeout", () -> link.stats().timeouts() == 1);
            await("watchdog reset seen", () -> link.boardResets() == 2);
            for (int ch = 0; ch < 3; ch++) {
                board.awaitWidth(ch, expectedUs(new int[] {30, 60, 120}[ch]), TOLERANCE_US, Duration.ofSeconds(5));
            }
            assertEquals(1, link.stats().timeouts(), "no second timeout");
            assertTrue(link.isConnected(), "the link kept its device");
        }
    }

    /**
     * A soft reset (ctrl-x; {@code glovearm-client doctor} sends one to read the banner) waits
     * for the watchdog with interrupts off. A pulse under way at that moment must not stay high
     * meanwhile, which a servo reads as far beyond its range, nor be cut short: every width
     * measured through a dozen resets is the pose's own, or the channel is silent.
     */
    @Test
    void aSoftResetNeitherStretchesNorCutsAPulse() throws Exception {
        int[] pose = {45, 90, 135, 90, 90};
        double[] widthsUs = new double[pose.length];
        for (int ch = 0; ch < pose.length; ch++) {
            widthsUs[ch] = expectedUs(pose[ch]);
        }
        try (EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 10);
             BoardConsole console = new BoardConsole(board.link())) {
            assertEquals("ok", console.command("$0=0"));
            for (int reset = 0; reset < 12; reset++) {
                assertEquals("ok", console.command("(45,90,135)"), "reset " + reset);
                for (int ch = 0; ch < pose.length; ch++) {
                    board.awaitWidth(ch, widthsUs[ch], TOLERANCE_US, Duration.ofSeconds(5));
                }
                long mark = board.mark();
                Thread.sleep(reset * 3); // the ctrl-x lands at another point of the 20 ms frame each time
                console.send("\u0018");
                assertEquals("glovearm 0.1.0 reset:soft", console.awaitLineStartingWith("glovearm", 3_000));
                List<EmulatedBoard.Pulse> odd = board.pulsesAwayFrom(mark, widthsUs, TOLERANCE_US).stream()
                        .filter(p -> p.widthUs() != 0)
                        .toList();
                assertTrue(odd.isEmpty(), "reset " + reset + ": pulses of other widths " + odd);
            }
        }
    }
}
