package org.glovearm.client.link.server;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/**
 * One connection to the server, greeted: connects, sends the hello, waits for the welcome.
 * Then {@link #send} (any thread, serialised) and {@link #read} (one reader thread) move lines.
 */
final class ServerConnection implements AutoCloseable {
    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final LineFramer framer = new LineFramer(NetCodec.MAX_SERVER_LINE_BYTES);
    private final ArrayDeque<String> lines = new ArrayDeque<>();
    private final byte[] buffer = new byte[4096];
    private final ServerMessage.Welcome welcome;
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

    private ServerConnection(Socket socket, ServerEndpoint endpoint, Role role, String follow, int timeoutMs)
            throws IOException, NetProtocolException {
        this.socket = socket;
        socket.setTcpNoDelay(true);
        socket.setSoTimeout(timeoutMs);
        this.in = socket.getInputStream();
        this.out = socket.getOutputStream();
        send(new ClientMessage.Hello(NetCodec.VERSION, role, endpoint.name(), endpoint.token(), follow).line());
        ServerMessage first = read();
        if (first instanceof ServerMessage.Welcome) {
            welcome = (ServerMessage.Welcome) first;
        } else if (first instanceof ServerMessage.Error) {
            ServerMessage.Error e = (ServerMessage.Error) first;
            throw new NetProtocolException(e.error() == null ? org.glovearm.protocol.net.NetError.BAD_SYNTAX : e.error(),
                    "server refused " + endpoint + ": " + e.line());
        } else {
            throw new IOException("server closed before welcoming " + endpoint);
        }
    }

    /** Connects and greets; a refusal comes back as {@link NetProtocolException} with the server's code. */
    static ServerConnection open(ServerEndpoint endpoint, Role role, String follow, int timeoutMs)
            throws IOException, NetProtocolException {
        Socket socket = endpoint.sockets().createSocket();
        try {
            socket.connect(new InetSocketAddress(endpoint.host(), endpoint.port()), timeoutMs);
            return new ServerConnection(socket, endpoint, role, follow, timeoutMs);
        } catch (IOException | NetProtocolException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    ServerMessage.Welcome welcome() {
        return welcome;
    }

    /** The server's idle limit: the client sends something at least this often (a third of it). */
    long keepAliveMs() {
        return Math.max(100, welcome.idleMs() / 3);
    }

    void setReadTimeoutMs(int ms) throws IOException {
        socket.setSoTimeout(ms);
    }

    synchronized void send(String line) throws IOException {
        out.write((line + "\n").getBytes(StandardCharsets.ISO_8859_1));
        out.flush();
    }

    /**
     * The next message; null when the server closed the connection. A line that does not parse
     * comes back as an {@link ServerMessage.Error} with code 1, so a newer server cannot stop us.
     * Read timeouts surface as {@link java.net.SocketTimeoutException}.
     */
    ServerMessage read() throws IOException {
        while (lines.isEmpty()) {
            int n = in.read(buffer);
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

    @Override
    public void close() {
        try {
            socket.close();
        } catch (IOException ignored) {
            // Closing a broken socket has nothing left to report.
        }
    }
}
