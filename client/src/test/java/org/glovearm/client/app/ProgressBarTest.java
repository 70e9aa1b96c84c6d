// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

class ProgressBarTest {
    @Test
    void redrawsInPlaceAtMostEveryPeriodAndEndsTheLine() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        ProgressBar bar = new ProgressBar(new PrintStream(bytes, true, StandardCharsets.US_ASCII), 60, 1000);
        for (int i = 0; i < 60; i++) {
            bar.frameDone(i * 50_000_000L); // 20 fps for 3 s
        }
        bar.finish(60 * 50_000_000L);
        String out = bytes.toString(StandardCharsets.US_ASCII);

        assertEquals(4, out.chars().filter(ch -> ch == '\r').count(), out); // draws at 0, 1, 2 s and the finish
        assertTrue(out.endsWith("] 100%  60/60 frames   20.0 fps\n"), out);
        assertTrue(out.contains("[" + "#".repeat(11) + ".".repeat(19) + "]  35%  21/60"), out);
    }

    @Test
    void aLiveSourceWithoutLengthShowsCountAndRate() {
        ProgressBar bar = new ProgressBar(new PrintStream(new ByteArrayOutputStream()), -1, 1000);
        bar.frameDone(0);
        bar.frameDone(500_000_000L);
        assertEquals("2 frames    4.0 fps", bar.line(500_000_000L));
    }
}
