// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;

/**
 * Captures what the client logs while it is open: ConsoleLog (common-protocol), the logging handler, writes to
 * whatever {@code System.err} is at the time of each line. Tests read the lines a user would see.
 */
public final class LogCapture implements AutoCloseable {
    private final PrintStream original = System.err;
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();

    public LogCapture() {
        System.setErr(new PrintStream(bytes, true, StandardCharsets.UTF_8));
    }

    /** The lines logged so far that contain {@code text}, in order. */
    public synchronized List<String> linesContaining(String text) {
        System.err.flush();
        return Arrays.stream(bytes.toString(StandardCharsets.UTF_8).split("\n"))
                .filter(l -> l.contains(text))
                .toList();
    }

    @Override
    public void close() {
        System.setErr(original);
        original.print(bytes.toString(StandardCharsets.UTF_8)); // still in the test's output
    }
}
