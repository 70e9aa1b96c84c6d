// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.glovearm.server.auth.Tokens;

/** Starts servers on 127.0.0.1 with an ephemeral port and fixed test tokens; waits for what other threads do. */
public final class ServerTestSupport {
    private ServerTestSupport() {
    }

    static ServerConfig.Builder config(Path dir) {
        return ServerConfig.builder(dir)
                .tokens(Tokens.generate(new SecureRandom()))
                .announce(new PrintStream(new ByteArrayOutputStream()))
                .closeGraceMs(500);
    }

    static GloveServer start(Path dir) throws IOException {
        return GloveServer.start(config(dir).build());
    }

    /**
     * Waits for something another thread (a server's, a broker's) makes true. Real time because
     * that thread runs on real time; the 20 s bound only catches a hang, never a slow machine.
     */
    public static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(10);
        }
    }
}
