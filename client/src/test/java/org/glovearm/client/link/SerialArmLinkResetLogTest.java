// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/**
 * What the user reads when the board resets. Opening an Uno's port resets it, so its banner before
 * any reply is the board starting (info); a reset in mid-session is a warning, and a brown-out says
 * what usually causes it: servos powered from the board. ConsoleLog writes to System.err as it is
 * at the time, so the log is captured.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
class SerialArmLinkResetLogTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(200, 10, 80, 200);

    @Test
    void theResetOnOpeningIsInfoAndOneInMidSessionAWarning() throws Exception {
        PrintStream oldErr = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            await("connected", link::isConnected);
            device.resetBoard();
            await("the first banner", () -> link.boardResets() == 1);
            link.submit(new ArmCommand(12, 34, 56));
            await("ack", () -> link.stats().acknowledged() == 1);
            device.resetBoard();
            await("the second banner", () -> link.boardResets() == 2);
        } finally {
            System.setErr(oldErr);
        }
        String log = err.toString(StandardCharsets.UTF_8);
        assertTrue(log.contains("client: arm board started: glovearm "), log);
        assertEquals(1, log.lines().filter(l -> l.contains(": warning: arm board reset: glovearm ")).count(),
                log);
    }

    @Test
    void aBrownOutOrAWatchdogResetSaysWhatItMeans() {
        assertTrue(SerialArmLink.resetAdvice("glovearm 0.1.0 reset:brownout")
                .contains("never power the servos from the board's 5 V pin"));
        assertTrue(SerialArmLink.resetAdvice("glovearm 0.1.0 reset:watchdog").contains("watchdog restarted it"));
        assertEquals("", SerialArmLink.resetAdvice("glovearm 0.1.0 reset:external"));
        assertEquals("", SerialArmLink.resetAdvice("glovearm 0.1.0 reset:power"));
    }
}
