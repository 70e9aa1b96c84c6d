// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.util.concurrent.atomic.AtomicInteger;
import org.glovearm.sim.arm.SimulatedArm;

/**
 * Test wiring: one {@link SimulatedArm} behind in-memory cables. Each {@link #open()} plugs in a
 * fresh cable to the same arm; {@link #unplug()} pulls the current one out mid-stream, as a USB
 * cable does; {@link #refuseOpen} makes the port vanish; {@link #mute} makes the board hang.
 */
public final class SimulatedArmTwin implements DeviceConnection.Opener {
    private final SimulatedArm arm = new SimulatedArm(System::currentTimeMillis);
    private final AtomicInteger opens = new AtomicInteger();
    private volatile Cable current;
    private volatile boolean refuseOpen;
    private volatile boolean mute;

    public SimulatedArm arm() {
        return arm;
    }

    public int opens() {
        return opens.get();
    }

    public void refuseOpen(boolean refuse) {
        this.refuseOpen = refuse;
    }

    public void mute(boolean mute) {
        this.mute = mute;
    }

    /** The board resets (power glitch, watchdog): it sends its banner on the current cable. */
    public void resetBoard() throws IOException {
        Cable c = current;
        if (c != null) {
            arm.reset("power", c.armReplies);
        }
    }

    public void unplug() throws IOException {
        Cable c = current;
        if (c != null) {
            c.close();
        }
    }

    @Override
    public DeviceConnection open() throws IOException {
        if (refuseOpen) {
            throw new IOException("no such device (test)");
        }
        opens.incrementAndGet();
        current = new Cable();
        return current;
    }

    @Override
    public String describe() {
        return "simulated arm";
    }

    private final class Cable implements DeviceConnection {
        private final PipedInputStream fromArm = new PipedInputStream(4096);
        private final PipedOutputStream armReplies = new PipedOutputStream(fromArm);
        private volatile boolean closed;
        private final OutputStream toArm = new OutputStream() {
            @Override
            public void write(int b) throws IOException {
                write(new byte[] {(byte) b}, 0, 1);
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                if (closed) {
                    throw new IOException("cable unplugged");
                }
                if (!mute) {
                    arm.receive(b, off, len, armReplies);
                }
            }
        };

        Cable() throws IOException {
        }

        @Override
        public InputStream input() {
            return fromArm;
        }

        @Override
        public OutputStream output() {
            return toArm;
        }

        @Override
        public void close() throws IOException {
            closed = true;
            armReplies.close();
        }
    }
}
