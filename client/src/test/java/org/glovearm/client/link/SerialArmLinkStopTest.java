// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * {@link SerialArmLink#stop} and {@link SerialArmLink#resume}: the real-time bytes {@code !} and
 * {@code ~}.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
@Timeout(30)
class SerialArmLinkStopTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(200, 10, 80);

    @Test
    void stopHoldsTheJavaTwinWhereItIsAndDropsCommandsUntilResume() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            ArmCommand held = new ArmCommand(10, 20, 30);
            link.submit(held);
            await("ack", () -> link.stats().acknowledged() == 1);
            link.stop();
            assertEquals(SimulatedArm.State.STOP, device.arm().state(), "the stop byte is acted on at once");
            for (int i = 0; i < 20; i++) {
                link.submit(new ArmCommand(100 + i, 100, 100));
            }
            assertEquals(20, link.droppedWhileStopped());
            assertEquals(1, link.stats().sent(), "nothing is written while stopped");
            assertTrue(link.isIdle());
            assertEquals(held, device.arm().pose());
            assertEquals(0, device.arm().errors());

            link.resume();
            assertEquals(SimulatedArm.State.RUN, device.arm().state());
            assertEquals(held, device.arm().pose(), "resume alone moves nothing");
            ArmCommand next = new ArmCommand(40, 50, 60);
            link.submit(next);
            await("ack after resume", () -> link.stats().acknowledged() == 2);
            assertEquals(next, device.arm().pose());
            assertEquals(0, link.stats().rejected());
        }
    }

    @Test
    void aStoppedLinkResendsNoPoseWhenTheBoardResets() throws Exception {
        SimulatedArmTwin device = new SimulatedArmTwin();
        try (SerialArmLink link = new SerialArmLink(device, FAST)) {
            link.submit(new ArmCommand(10, 20, 30));
            await("ack", () -> link.stats().acknowledged() == 1);
            link.stop();
            device.resetBoard();
            await("banner seen", () -> link.boardResets() == 1);
            Thread.sleep(300); // longer than a reply timeout: a resend would have been written by now
            assertEquals(1, link.stats().sent(), "the reset board keeps sending no pulses");
            assertEquals(SimulatedArm.State.OFF, device.arm().state());
            link.resume();
            link.submit(new ArmCommand(1, 2, 3));
            await("ack after resume", () -> link.stats().acknowledged() == 2);
            assertEquals(new ArmCommand(1, 2, 3), device.arm().pose());
        }
    }

    /** A board that never answers, recording every byte the link writes, per connection. */
    private static final class SilentBoard implements DeviceConnection.Opener {
        final List<ByteArrayOutputStream> wires = new CopyOnWriteArrayList<>();

        @Override
        public DeviceConnection open() throws IOException {
            ByteArrayOutputStream wire = new ByteArrayOutputStream();
            wires.add(wire);
            PipedInputStream fromBoard = new PipedInputStream();
            PipedOutputStream boardSide = new PipedOutputStream(fromBoard);
            OutputStream toBoard = new OutputStream() {
                @Override
                public void write(int b) {
                    synchronized (wire) {
                        wire.write(b);
                    }
                }
            };
            return new DeviceConnection() {
                @Override
                public InputStream input() {
                    return fromBoard;
                }

                @Override
                public OutputStream output() {
                    return toBoard;
                }

                @Override
                public void close() throws IOException {
                    boardSide.close();
                }
            };
        }

        String written(int connection) {
            ByteArrayOutputStream wire = wires.get(connection);
            synchronized (wire) {
                return wire.toString(StandardCharsets.US_ASCII);
            }
        }
    }

    @Test
    void theStopByteGoesOutWhileACommandAwaitsItsReplyAndTheWaitingCommandNeverDoes() throws Exception {
        SilentBoard board = new SilentBoard();
        try (SerialArmLink link = new SerialArmLink(board, new SerialArmLink.Timing(1_000, 10, 80, 50))) {
            await("connected", link::isConnected);
            link.submit(new ArmCommand(1, 1, 1));
            link.submit(new ArmCommand(2, 2, 2)); // two lines in flight: the window is full
            link.submit(new ArmCommand(3, 3, 3)); // waits behind the unanswered lines
            link.stop();
            assertEquals("(1,1,1)\n(2,2,2)\n!", board.written(0), "the stop is not queued behind the replies");
            assertEquals(0, link.stats().timeouts(), "written while the lines still awaited their replies");
            assertEquals(1, link.droppedWhileStopped(), "the waiting command was dropped");
            // The board answers nothing: timeout, failed status queries, reconnect, and there the
            // link says stop again, since the board may never have seen it.
            await("reconnected", () -> board.wires.size() >= 2 && !board.written(1).isEmpty());
            assertTrue(board.written(1).startsWith("!"), board.written(1));
            assertFalse(board.written(0).contains("(3,3,3)") || board.written(1).contains("(3,3,3)"));
            link.resume();
            assertTrue(board.written(board.wires.size() - 1).endsWith("~"));
        }
    }
}
