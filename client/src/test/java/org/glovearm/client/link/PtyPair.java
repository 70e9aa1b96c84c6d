package org.glovearm.client.link;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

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
