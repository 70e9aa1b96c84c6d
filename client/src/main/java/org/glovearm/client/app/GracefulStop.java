package org.glovearm.client.app;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * Lets SIGTERM (systemd's stop) or Ctrl-C end a command cleanly: a JVM shutdown hook asks the
 * command to stop, then holds the JVM until the command has finished (its last command drained to
 * the arm, its summary printed), for at most {@code waitMs}. Closing it marks the command finished
 * and removes the hook.
 */
final class GracefulStop implements AutoCloseable {
    private final CountDownLatch finished = new CountDownLatch(1);
    private final Thread hook;

    private GracefulStop(Runnable requestStop, long waitMs) {
        hook = new Thread(() -> {
            requestStop.run();
            try {
                finished.await(waitMs, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "client-shutdown");
    }

    /** Installs the hook; {@code requestStop} must return at once (the command then winds down). */
    static GracefulStop install(Runnable requestStop, long waitMs) {
        GracefulStop g = new GracefulStop(requestStop, waitMs);
        Runtime.getRuntime().addShutdownHook(g.hook);
        return g;
    }

    @Override
    public void close() {
        // Only now may a stopping JVM halt: the hook waits for this, so the output is complete.
        finished.countDown();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // The JVM is already stopping: the hook is running and waits for us.
        }
    }
}
