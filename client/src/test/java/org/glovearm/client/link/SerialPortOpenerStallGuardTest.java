// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/** The write guard of {@link SerialPortOpener}: a stalled output queue fails the write at once. */
class SerialPortOpenerStallGuardTest {
    private final ByteArrayOutputStream device = new ByteArrayOutputStream();
    private final AtomicInteger queued = new AtomicInteger();
    private final SerialPortOpener.StallGuard guard =
            new SerialPortOpener.StallGuard(device, queued::get, "/dev/ttyTEST");

    @Test
    void writesPassWhileTheQueueIsWithinTheLimit() throws IOException {
        queued.set(SerialPortOpener.MAX_QUEUED_OUTPUT_BYTES);
        guard.write("(1,2,3)\n".getBytes(StandardCharsets.US_ASCII));
        guard.write('!');
        assertArrayEquals("(1,2,3)\n!".getBytes(StandardCharsets.US_ASCII), device.toByteArray());
    }

    @Test
    void aStalledQueueFailsTheWriteNamingThePortAndWritesNothing() {
        queued.set(SerialPortOpener.MAX_QUEUED_OUTPUT_BYTES + 1);
        IOException e = assertThrows(IOException.class, () -> guard.write("(1,2,3)\n".getBytes(StandardCharsets.US_ASCII)));
        assertTrue(e.getMessage().contains("/dev/ttyTEST"), e.getMessage());
        assertThrows(IOException.class, () -> guard.write('~'));
        assertEquals(0, device.size());
    }
}
