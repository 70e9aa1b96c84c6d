// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A refused hello leaves a WARN with the peer's address and a count in {@code status}. */
class RefusalLogTest {
    @TempDir
    Path dir;

    private final PrintStream realErr = System.err;
    private final ByteArrayOutputStream log = new ByteArrayOutputStream();

    @BeforeEach
    void captureLog() {
        // ConsoleLog, the server's log handler, writes to whatever System.err is at each line.
        System.setErr(new PrintStream(new OutputStream() {
            @Override
            public synchronized void write(int b) {
                log.write(b);
                realErr.write(b);
            }

            @Override
            public synchronized void write(byte[] b, int off, int len) {
                log.write(b, off, len);
                realErr.write(b, off, len);
            }
        }, true, StandardCharsets.UTF_8));
    }

    @AfterEach
    void restoreErr() {
        System.setErr(realErr);
    }

    private static String refusal(GloveServer server, String hello) throws Exception {
        try (LineClient c = new LineClient(server.port())) {
            c.send(hello);
            return c.read();
        }
    }

    @Test
    void wrongTokenUnknownRoleAndVersionAreLoggedWithThePeerAndCounted() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir)) {
            assertTrue(refusal(server, "hello v=1 role=arm name=a token=wrong").startsWith("error:12 "));
            assertTrue(refusal(server, "hello v=1 role=king name=b token=x").startsWith("error:1 "));
            assertTrue(refusal(server, "hello v=9 role=arm name=c token=x").startsWith("error:10 "));
            try (LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null)) {
                ctl.send("status");
                assertEquals("begin status 1", ctl.read());
                assertTrue(ctl.read().startsWith("client name=panel "));
                assertEquals("refused token=1 version=1 syntax=1 name=0 handshake=0 other=0", ctl.read());
                assertEquals("end status", ctl.read());
            }
        }
        String[] warns = Arrays.stream(log.toString(StandardCharsets.UTF_8).split("\n"))
                .filter(l -> l.contains("warning: refused /127.0.0.1:")).toArray(String[]::new);
        assertEquals(3, warns.length, String.join("\n", warns));
        assertTrue(warns[0].contains(": error:12 "), warns[0]);
        assertTrue(warns[1].contains(": error:1 ") && warns[1].contains("king"), warns[1]);
        assertTrue(warns[2].contains(": error:10 client speaks v=9"), warns[2]);
    }
}
