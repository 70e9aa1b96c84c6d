// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.glovearm.client.base.Outage;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * A board whose port opens but which answers nothing (hung with its watchdog off, other firmware,
 * the wrong device): every attempt opens the port, times out and gives up. The log must say so
 * once, as for an unplugged board ({@link Outage}), not "open again", "no reply" and "no status"
 * on every attempt; and once it answers, that it is back.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
@Timeout(60)
class SerialArmLinkOutageLogTest {
    /** Reply 100 ms, status 100 ms: an attempt takes about 0.4 s, and each is "good" (>= 80 ms). */
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(100, 10, 80, 100);

    @Test
    void aBoardThatOpensAndAnswersNothingIsOneOutageNotThreeLinesPerAttempt() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (LogCapture log = new LogCapture(); SerialArmLink link = new SerialArmLink(device, FAST)) {
            link.submit(new ArmCommand(1, 2, 3));
            await("ack", () -> link.stats().acknowledged() == 1);
            device.mute(true);
            link.submit(new ArmCommand(4, 5, 6));
            await("four attempts after the board fell silent", () -> device.opens() >= 5);
            List<String> warnings = log.linesContaining(": warning: ");
            assertEquals(2, warnings.size(), "the timeout and the give-up, once: " + warnings);
            assertTrue(warnings.get(0).contains("no reply to (4,5,6) within 100 ms"), warnings.toString());
            assertTrue(warnings.get(1).contains("board answers no status query; retrying in"), warnings.toString());
            assertEquals(List.of(), log.linesContaining(" again"), "not back while it says nothing");

            device.mute(false);
            await("it says the board is back", () -> log.linesContaining(" again").size() == 1);
            assertTrue(log.linesContaining(" again").get(0).contains("arm link open on simulated arm again, "));
            link.submit(new ArmCommand(7, 8, 9)); // as the client's hold re-sends every 250 ms
            await("the pose after it is back", () -> new ArmCommand(7, 8, 9).equals(device.arm().pose()));
        }
    }
}
