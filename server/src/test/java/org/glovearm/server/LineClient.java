// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.util.function.Predicate;
import org.glovearm.protocol.net.Role;

/** The tests' one TCP line client (an arm, a source, an observer beside what is tested): writes what it is told, reads lines with a bounded wait. */
public final class LineClient implements AutoCloseable {
    static final int READ_TIMEOUT_MS = 5_000;
    final Socket socket;
    private final BufferedReader in;
    private final OutputStream out;

    public LineClient(int port) throws IOException {
        this(new Socket(InetAddress.getLoopbackAddress(), port));
    }

    /** Over a socket already connected (a TLS one, say). */
    public LineClient(Socket connected) throws IOException {
        socket = connected;
        socket.setTcpNoDelay(true);
        socket.setSoTimeout(READ_TIMEOUT_MS);
        in = new BufferedReader(new InputStreamReader(socket.getInputStream(), StandardCharsets.ISO_8859_1));
        out = socket.getOutputStream();
    }

    /** Connects and completes a hello; fails unless the server welcomes it. */
    public static LineClient hello(GloveServer server, Role role, String name, String follow) throws IOException {
        return hello(new LineClient(server.port()), server, role, name, follow);
    }

    /** Completes a hello on {@code c}; fails (and closes it) unless the server welcomes it. */
    static LineClient hello(LineClient c, GloveServer server, Role role, String name, String follow) throws IOException {
        c.send("hello v=1 role=" + role.wireName() + " name=" + name + " token=" + server.tokens().of(role)
                + (follow == null ? "" : " follow=" + follow));
        String welcome = c.read();
        if (welcome == null || !welcome.startsWith("welcome v=1 name=" + name + " role=" + role.wireName())) {
            c.close();
            throw new IOException("not welcomed: " + welcome);
        }
        return c;
    }

    public void send(String line) throws IOException {
        sendRaw((line + "\n").getBytes(StandardCharsets.ISO_8859_1));
    }

    void sendRaw(byte[] bytes) throws IOException {
        out.write(bytes);
        out.flush();
    }

    /** The next line, or null at end of stream; throws when nothing comes within the timeout. */
    public String read() throws IOException {
        return in.readLine();
    }

    /** The next line, or null if the stream ended or nothing arrived in {@code ms}. */
    public String poll(int ms) throws IOException {
        socket.setSoTimeout(ms);
        try {
            return in.readLine();
        } catch (SocketTimeoutException e) {
            return null;
        } finally {
            socket.setSoTimeout(READ_TIMEOUT_MS);
        }
    }

    /** Reads lines until one equals {@code wanted}; false when {@code ms} pass first. */
    public boolean awaitLine(String wanted, long ms) throws IOException {
        return awaitMatch(wanted::equals, ms) != null;
    }

    /** Reads lines until one matches; null when {@code ms} pass first or the stream ends. */
    public String awaitMatch(Predicate<String> wanted, long ms) throws IOException {
        long deadline = System.nanoTime() + ms * 1_000_000;
        while (System.nanoTime() < deadline) {
            String line = poll((int) Math.max(1, (deadline - System.nanoTime()) / 1_000_000));
            if (line == null) {
                return null;
            }
            if (wanted.test(line)) {
                return line;
            }
        }
        return null;
    }

    /** Reads until end of stream (bounded by the read timeout); the last line seen, or null. */
    String readUntilClosed() throws IOException {
        String last = null;
        for (String line = in.readLine(); line != null; line = in.readLine()) {
            last = line;
        }
        return last;
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
