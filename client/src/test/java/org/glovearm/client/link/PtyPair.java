// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.glovearm.sim.arm.SimulatedArm;

/**
 * A pseudo-terminal pair made by {@code socat} (Debian package socat), for tests that need a real
 * serial device file: whatever is written to one end comes out of the other.
 */
public final class PtyPair implements AutoCloseable {
    private final Process socat;
    public final Path a;
    public final Path b;

    public PtyPair(Path dir) throws IOException, InterruptedException {
        a = dir.resolve("pty-a");
        b = dir.resolve("pty-b");
        socat = new ProcessBuilder("socat", "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b)
                .redirectErrorStream(true).start();
        long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
        while (!(Files.exists(a) && Files.exists(b))) {
            if (!socat.isAlive() || System.nanoTime() > deadline) {
                throw new IOException("socat did not create a pty pair (is the socat package installed?)");
            }
            Thread.sleep(10);
        }
    }

    /**
     * Puts {@code arm} behind end {@code b}, as a board on a USB cable: a daemon thread feeds it
     * what arrives there and writes its replies back, until the pair closes.
     */
    public void serve(SimulatedArm arm) {
        Thread board = new Thread(() -> {
            try (InputStream in = new FileInputStream(b.toFile());
                 OutputStream out = new FileOutputStream(b.toFile())) {
                byte[] buf = new byte[64];
                int n;
                while ((n = in.read(buf)) >= 0) {
                    arm.receive(buf, 0, n, out);
                }
            } catch (IOException e) {
                // the pty closed at the end of the test
            }
        }, "test-board");
        board.setDaemon(true);
        board.start();
    }

    @Override
    public void close() {
        socat.destroy();
        try {
            socat.waitFor();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
