// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.function.BooleanSupplier;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/**
 * Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
class SerialArmLinkTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(200, 10, 80);

    static void await(String what, BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + Duration.ofSeconds(10).toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(5);
        }
    }

    @Test
    void commandsReachTheArmAndAreAcknowledged() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            ArmCommand last = new ArmCommand(10, 20, 30);
            link.submit(new ArmCommand(90, 90, 90));
            await("first ack", () -> link.stats().acknowledged() == 1);
            link.submit(last);
            await("second ack", () -> link.stats().acknowledged() == 2);
            assertEquals(last, device.arm().pose());
            LinkStats s = link.stats();
            assertEquals(2, s.sent());
            assertEquals(0, s.rejected());
            assertEquals(0, s.timeouts());
        }
    }

    @Test
    void latestValueWinsWhileTheBoardIsBusyAndSubmitNeverBlocks() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            await("connected", link::isConnected);
            device.mute(true); // no reply comes: after two lines the window is full for 200 ms
            link.submit(new ArmCommand(1, 1, 1));
            assertEquals(1, link.stats().sent(), "written by submit itself");
            long startNs = System.nanoTime();
            for (int i = 0; i <= 180; i++) {
                link.submit(new ArmCommand(i, 0, 0));
            }
            long tookMs = (System.nanoTime() - startNs) / 1_000_000;
            // Not a speed check (a shared machine stalls at will): a submit that waited for the
            // full window, even for one reply timeout of 200 ms in ten, would take 3.6 s or more.
            assertTrue(tookMs < 3_000, "181 submits took " + tookMs + " ms while the link was busy");
            assertEquals(2, link.stats().sent(), "(0,0,0) filled the second place in flight");
            device.mute(false);
            await("timeout then newest command acknowledged", () -> link.stats().acknowledged() == 1);
            assertEquals(new ArmCommand(180, 0, 0), device.arm().pose());
            assertEquals(1, link.stats().timeouts());
            assertEquals(179, link.stats().superseded(), "(1..179,0,0) were replaced while waiting");
        }
    }

    @Test
    void aVanishedDeviceIsReopenedAndCommandsFlowAgain() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            link.submit(new ArmCommand(5, 5, 5));
            await("ack before unplug", () -> link.stats().acknowledged() == 1);
            device.refuseOpen(true);
            device.unplug();
            for (int i = 0; i < 20; i++) { // the camera loop keeps submitting while the cable is out
                link.submit(new ArmCommand(6, 6, i));
                Thread.sleep(10);
            }
            device.refuseOpen(false);
            await("reconnected", () -> link.stats().reconnects() >= 1);
            link.submit(new ArmCommand(7, 7, 7));
            await("pose after reconnect", () -> new ArmCommand(7, 7, 7).equals(device.arm().pose()));
            assertTrue(device.opens() >= 2);
        }
    }

    @Test
    void closeStopsTheLinkEvenWhileThePortIsMissing() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        device.refuseOpen(true);
        SerialArmLink link = new SerialArmLink(device, FAST);
        link.submit(new ArmCommand(1, 2, 3));
        Thread.sleep(50); // the link's thread is in its back-off between refused opens
        long startNs = System.nanoTime();
        link.close();
        long tookMs = (System.nanoTime() - startNs) / 1_000_000;
        assertTrue(link.ioThreadEnded(), "close ended the link's thread");
        // close() gives the thread 2 s to end: it ended by being woken, not by that deadline.
        assertTrue(tookMs < 1_500, "close took " + tookMs + " ms");
        assertEquals(0, link.stats().sent());
        assertEquals(0, device.opens());
    }
}
