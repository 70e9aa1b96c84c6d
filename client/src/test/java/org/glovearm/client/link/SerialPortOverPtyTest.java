package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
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
            Thread board = new Thread(() -> serve(pty.b, arm), "test-board");
            board.setDaemon(true);
            board.start();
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

    private static void serve(Path port, SimulatedArm arm) {
        try (InputStream in = new FileInputStream(port.toFile());
             OutputStream out = new FileOutputStream(port.toFile())) {
            byte[] buf = new byte[64];
            int n;
            while ((n = in.read(buf)) >= 0) {
                arm.receive(buf, 0, n, out);
            }
        } catch (IOException e) {
            // the pty closed at the end of the test
        }
    }
}
