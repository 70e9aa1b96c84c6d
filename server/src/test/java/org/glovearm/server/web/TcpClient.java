package org.glovearm.server.web;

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
import org.glovearm.server.GloveServer;

/** A TCP protocol client for the web tests (an arm or a source beside the browser). */
final class TcpClient implements AutoCloseable {
    private final Socket socket;
    private final BufferedReader in;
    private final OutputStream out;

    private TcpClient(int port) throws IOException {
        socket = new Socket(InetAddress.getLoopbackAddress(), port);
        socket.setTcpNoDelay(true);
        in = new BufferedReader(new InputStreamReader(socket.getInputStream(), StandardCharsets.US_ASCII));
        out = socket.getOutputStream();
    }

    /** Connects with the role's token and waits for the welcome. */
    static TcpClient hello(GloveServer server, Role role, String name, String follow) throws IOException {
        TcpClient c = new TcpClient(server.port());
        c.send("hello v=1 role=" + role.wireName() + " name=" + name + " token=" + server.tokens().of(role)
                + (follow == null ? "" : " follow=" + follow));
        String welcome = c.poll(5_000);
        if (welcome == null || !welcome.startsWith("welcome v=1 name=" + name + " ")) {
            c.close();
            throw new IOException("not welcomed: " + welcome);
        }
        return c;
    }

    void send(String line) throws IOException {
        out.write((line + "\n").getBytes(StandardCharsets.US_ASCII));
        out.flush();
    }

    /** The next line, or null when none came within {@code ms} or the stream ended. */
    String poll(int ms) throws IOException {
        socket.setSoTimeout(ms);
        try {
            return in.readLine();
        } catch (SocketTimeoutException e) {
            return null;
        }
    }

    /** Reads lines until one equals {@code wanted}; false when {@code ms} pass first. */
    boolean awaitLine(String wanted, long ms) throws IOException {
        return awaitMatch(wanted::equals, ms) != null;
    }

    /** Reads lines until one matches; null when {@code ms} pass first or the stream ends. */
    String awaitMatch(Predicate<String> wanted, long ms) throws IOException {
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

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
