// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/**
 * One connection to the server, greeted: {@link #open} connects, sends the hello and waits for
 * the welcome. Then {@link #read} (one reader thread) and the writes move lines.
 *
 * <p>Two kinds, chosen by the endpoint's socket factory: plain TCP is a {@link ChannelConnection}
 * (non-blocking; {@link #canTrySend} is true, and {@link #trySend} writes what the kernel takes
 * at once, keeping the rest of a partial line in a backlog that {@link #flushBacklog} finishes
 * before any other line); TLS is a {@link SocketConnection} on a blocking socket, written with
 * {@link #send} only. Both frame the server's lines with one {@link LineFramer}.
 */
abstract sealed class ServerConnection implements AutoCloseable permits ChannelConnection, SocketConnection {
    private final LineFramer framer = new LineFramer(NetCodec.MAX_SERVER_LINE_BYTES);
    private final ArrayDeque<String> lines = new ArrayDeque<>();
    private final byte[] buffer = new byte[4096];
    private final LineFramer.Sink sink = new LineFramer.Sink() {
        @Override
        public void onLine(String line) {
            lines.add(line);
        }

        @Override
        public void onOverflow(long droppedBytes) {
            lines.add("error:3 server line of " + droppedBytes + " bytes dropped");
        }
    };
    private ServerMessage.Welcome welcome;

    /** Connects and greets; a refusal comes back as {@link NetProtocolException} with the server's code. */
    static ServerConnection open(ServerEndpoint endpoint, Role role, String follow, int timeoutMs)
            throws IOException, NetProtocolException {
        ServerConnection c = endpoint.isPlainTcp()
                ? ChannelConnection.connect(endpoint, timeoutMs)
                : SocketConnection.connect(endpoint, timeoutMs);
        try {
            c.greet(endpoint, role, follow);
            return c;
        } catch (IOException | NetProtocolException | RuntimeException e) {
            c.close();
            throw e;
        }
    }

    private void greet(ServerEndpoint endpoint, Role role, String follow) throws IOException, NetProtocolException {
        send(new ClientMessage.Hello(NetCodec.VERSION, role, endpoint.name(), endpoint.token(), follow).line());
        ServerMessage first = read();
        if (first instanceof ServerMessage.Welcome w) {
            welcome = w;
        } else if (first instanceof ServerMessage.Error e) {
            throw new NetProtocolException(e.error() == null ? NetError.BAD_SYNTAX : e.error(),
                    "the server refused: " + e.line());
        } else {
            throw new IOException("the server closed the connection before welcoming this client");
        }
    }

    ServerMessage.Welcome welcome() {
        return welcome;
    }

    /** The server's idle limit: the client sends something at least this often (a third of it). */
    long keepAliveMs() {
        return Math.max(100, welcome.idleMs() / 3);
    }

    /** The bytes of one line as it goes on the wire. */
    static byte[] encode(String line) {
        return (line + "\n").getBytes(StandardCharsets.ISO_8859_1);
    }

    /**
     * The next message; null when the server closed the connection. A line that does not parse
     * comes back as an {@link ServerMessage.Error} with code 1, so a newer server cannot stop us.
     * A read timeout surfaces as {@link java.net.SocketTimeoutException}.
     */
    ServerMessage read() throws IOException {
        while (lines.isEmpty()) {
            int n = readSome(buffer);
            if (n < 0) {
                return null;
            }
            framer.feed(buffer, 0, n, sink);
        }
        String line = lines.poll();
        try {
            return NetCodec.parseServer(line);
        } catch (NetProtocolException e) {
            return new ServerMessage.Error(e.error(), "unreadable server line: " + e.getMessage());
        }
    }

    /**
     * Reads at least one byte into {@code into}, waiting at most the read timeout; -1 at the end
     * of the stream. Only {@link #read} calls it, on the one reader thread.
     */
    abstract int readSome(byte[] into) throws IOException;

    /** How long a read (and, on plain TCP, a blocking {@link #send}) may wait. */
    abstract void setReadTimeoutMs(int ms) throws IOException;

    /**
     * Writes the whole line, waiting as long as needed (on plain TCP at most the read timeout,
     * then {@link java.net.SocketTimeoutException}). Any thread; lines never interleave. Not for
     * a connection whose lines a latency-critical thread also {@link #trySend}s: it holds the
     * write lock while it waits.
     */
    abstract void send(String line) throws IOException;

    /** True when {@link #trySend} is available: plain TCP on a non-blocking channel. */
    abstract boolean canTrySend();

    /**
     * Writes what the kernel takes of {@code line} now, never waiting. True when the line was
     * taken: whole, or begun with its rest kept in the backlog. False, with nothing written, while
     * the backlog holds the rest of an earlier line or when the kernel took no byte.
     */
    abstract boolean trySend(String line) throws IOException;

    /** Writes what the kernel takes of the backlog now; true when it is empty. */
    abstract boolean flushBacklog() throws IOException;

    /** Bytes of a partly written line still waiting for the kernel (never more than one line). */
    abstract int backlogBytes();

    /** Waits at most {@code timeoutMs} until the kernel can take bytes again (one thread at a time). */
    abstract void awaitWritable(long timeoutMs) throws IOException;

    /** Closes the connection from any thread; a blocked read or wait ends with an {@link IOException}. */
    @Override
    public abstract void close();
}
