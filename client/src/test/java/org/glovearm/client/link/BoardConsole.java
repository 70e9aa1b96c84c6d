// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.LineFramer;

/**
 * A raw line console to the board for tests: writes bytes as given and hands back each line the
 * board sends, like a terminal program. Opens the port with the same {@link SerialPortOpener} the
 * link uses. Threads: {@code board-console-reader}.
 */
final class BoardConsole implements AutoCloseable {
    private final DeviceConnection connection;
    private final LinkedBlockingQueue<String> lines = new LinkedBlockingQueue<>();
    private final Thread reader;

    BoardConsole(Path port) throws IOException {
        connection = new SerialPortOpener(port.toString(), 9600).open();
        reader = new Thread(this::read, "board-console-reader");
        reader.setDaemon(true);
        reader.start();
    }

    void send(String text) throws IOException {
        connection.output().write(text.getBytes(StandardCharsets.ISO_8859_1));
        connection.output().flush();
    }

    /** The next line from the board; fails after {@code timeoutMs}. */
    String nextLine(long timeoutMs) throws InterruptedException {
        String line = lines.poll(timeoutMs, TimeUnit.MILLISECONDS);
        if (line == null) {
            throw new AssertionError("no line from the board within " + timeoutMs + " ms");
        }
        return line;
    }

    /** Sends one line and returns the board's reply to it: the first ok or error:N line. */
    String command(String line) throws IOException, InterruptedException {
        return command(line, new ArrayList<>());
    }

    /** As {@link #command(String)}; lines before the reply (a listing, messages) go to {@code before}. */
    String command(String line, List<String> before) throws IOException, InterruptedException {
        send(line + "\n");
        while (true) {
            String reply = nextLine(2_000);
            if (reply.equals("ok") || reply.startsWith("error:")) {
                return reply;
            }
            before.add(reply);
        }
    }

    /** Skips lines until one starts with {@code prefix}, and returns it. */
    String awaitLineStartingWith(String prefix, long timeoutMs) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(timeoutMs);
        while (true) {
            String line = nextLine(Math.max(1, TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime())));
            if (line.startsWith(prefix)) {
                return line;
            }
        }
    }

    /** Forgets lines received so far, e.g. a banner from start-up. */
    void drain() {
        lines.clear();
    }

    @Override
    public void close() throws IOException {
        connection.close();
        try {
            reader.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void read() {
        LineFramer framer = new LineFramer(128);
        LineFramer.Sink sink = LineFramer.Sink.of(lines::add, dropped -> lines.add("<overflow " + dropped + ">"));
        try {
            framer.feedAll(connection.input(), sink);
        } catch (IOException e) {
            // the console or the board went away
        }
    }
}
