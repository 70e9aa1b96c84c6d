// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.link.SerialPortOpener;

/**
 * Lets SIGTERM (systemd's stop) or Ctrl-C end a command cleanly: a JVM shutdown hook asks the
 * command to stop, then holds the JVM until the command has finished (its last command drained to
 * the arm, its summary printed), for at most {@link #WAIT_MS}. Closing it marks the command
 * finished and removes the hook.
 */
final class GracefulStop implements AutoCloseable {
    /** How long a command may take to drain its last command to the links, part of {@link #WAIT_MS}. */
    static final long DRAIN_MS = 2_000;
    /**
     * How long the hook lets a stop take: one hold step of the state machine, the drain and each
     * link's close (a join of 2 s at worst) fit, inside the units' TimeoutStopSec=10.
     */
    static final long WAIT_MS = 8_000;

    private final CountDownLatch finished = new CountDownLatch(1);
    private final Thread hook;
    /** The hook is jSerialComm's to run (and cannot be removed again), not the JVM's. */
    private final boolean beforeSerialPorts;

    private GracefulStop(Runnable requestStop, boolean beforeSerialPorts) {
        this.beforeSerialPorts = beforeSerialPorts;
        hook = new Thread(() -> {
            requestStop.run();
            try {
                finished.await(WAIT_MS, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "client-shutdown");
    }

    /** Installs the hook; {@code requestStop} must return at once (the command then winds down). */
    static GracefulStop install(Runnable requestStop) {
        return install(requestStop, false);
    }

    /**
     * As {@link #install(Runnable)}; with {@code serialPortsOpen} the hook runs before jSerialComm
     * closes every open port at shutdown (its own hook does that, at the same time as the JVM's
     * other hooks): the serial link then drains its last command to a board that is still there,
     * and closes its port itself, instead of seeing the port vanish under it and logging a lost
     * device on every stop (issue #17, item 5).
     */
    static GracefulStop install(Runnable requestStop, boolean serialPortsOpen) {
        GracefulStop g = new GracefulStop(requestStop, serialPortsOpen);
        if (serialPortsOpen) {
            SerialPortOpener.runAtShutdownBeforePortsClose(g.hook);
        } else {
            Runtime.getRuntime().addShutdownHook(g.hook);
        }
        return g;
    }

    @Override
    public void close() {
        // Only now may a stopping JVM halt: the hook waits for this, so the output is complete.
        finished.countDown();
        if (beforeSerialPorts) {
            return; // jSerialComm keeps it; at exit it finds the command finished and returns at once
        }
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // The JVM is already stopping: the hook is running and waits for us.
        }
    }
}
