// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/**
 * How the link recovers, against the firmware's twin: banner, resynchronisation, missing port.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
class SerialArmLinkRecoveryTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(200, 10, 80, 200);

    @Test
    void aBannerMakesTheLinkSendTheLastPoseAgain() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            ArmCommand pose = new ArmCommand(12, 34, 56);
            link.submit(pose);
            await("ack", () -> link.stats().acknowledged() == 1);
            // No check that the pose is gone after the reset: the link thread may read the banner
            // and resend before this thread looks (SimulatedArmProtocolTest covers the reset itself).
            device.resetBoard();
            await("resent after the banner", () -> pose.equals(device.arm().pose()));
            assertEquals(1, link.boardResets());
            assertEquals(2, link.stats().sent());
            assertEquals(1, link.stats().submitted());
        }
    }

    @Test
    void aBannerDoesNotReplaceANewerCommand() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            link.submit(new ArmCommand(1, 1, 1));
            await("ack", () -> link.stats().acknowledged() == 1);
            device.mute(true); // no replies: two lines fill the window, a third waits
            link.submit(new ArmCommand(2, 2, 2));
            link.submit(new ArmCommand(3, 3, 3));
            await("both in flight", () -> link.stats().sent() == 3);
            link.submit(new ArmCommand(4, 4, 4));
            assertEquals(3, link.stats().sent(), "(4,4,4) waits behind the full window");
            device.mute(false);
            device.resetBoard(); // the banner: the last pose sent, (3,3,3), must not replace (4,4,4)
            await("newest pose", () -> new ArmCommand(4, 4, 4).equals(device.arm().pose()));
            assertEquals(4, link.stats().sent(), "(4,4,4) went once, (3,3,3) not again");
        }
    }

    @Test
    void aBoardThatAnswersNothingIsReopened() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            link.submit(new ArmCommand(1, 2, 3));
            await("ack", () -> link.stats().acknowledged() == 1);
            device.mute(true); // hung: neither replies nor status reports
            link.submit(new ArmCommand(4, 5, 6));
            await("timeout", () -> link.stats().timeouts() == 1);
            await("reopened after three unanswered status queries", () -> link.stats().reconnects() == 1);
            assertEquals(2, device.opens());
            device.mute(false);
            link.submit(new ArmCommand(7, 8, 9));
            await("pose after reopening", () -> new ArmCommand(7, 8, 9).equals(device.arm().pose()));
        }
    }

    @Test
    void aMissingPortIsAnIoErrorThatNamesIt() {
        IOException e = assertThrows(IOException.class,
                () -> new SerialPortOpener("/nonexistent/glovearm-tty", 9600).open());
        assertTrue(e.getMessage().contains("/nonexistent/glovearm-tty"), e.getMessage());
    }
}
