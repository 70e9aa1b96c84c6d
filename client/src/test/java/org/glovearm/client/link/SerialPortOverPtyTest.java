// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** jSerialComm on a real pty, the way the demo runs: the link on one end, the simulated arm on the other. */
class SerialPortOverPtyTest {
    @TempDir
    Path dir;

    @Test
    void jSerialCommLinkDrivesTheSimulatedArmThroughAPty() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            SimulatedArm arm = new SimulatedArm(System::currentTimeMillis);
            pty.serve(arm);
            try (SerialArmLink link = SerialArmLink.open(pty.a.toString(), 9600)) {
                for (int i = 0; i < 20; i++) {
                    link.submit(new ArmCommand(i * 9, 180 - i * 9, 90));
                    final long want = i + 1;
                    await("ack " + want, () -> link.stats().acknowledged() == want);
                }
                assertEquals(new ArmCommand(171, 9, 90), arm.pose());
                assertEquals(20, arm.received().size());
                assertEquals(0, link.stats().timeouts());
            }
        }
    }
}
