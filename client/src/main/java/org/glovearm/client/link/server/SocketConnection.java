// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import javax.net.ssl.SSLParameters;
import javax.net.ssl.SSLSocket;

/**
 * A server connection on a blocking socket from the endpoint's factory, for TLS: the TLS engine
 * sits behind the socket's streams, so it cannot hand bytes over without blocking. Only the
 * link's own thread writes here ({@link #canTrySend} is false); TLS is outside the latency goal.
 */
final class SocketConnection extends ServerConnection {
    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final WriteListener writes;

    private SocketConnection(Socket socket, WriteListener writes) throws IOException {
        this.socket = socket;
        this.in = socket.getInputStream();
        this.out = socket.getOutputStream();
        this.writes = writes;
    }

    static SocketConnection connect(ServerEndpoint endpoint, int timeoutMs) throws IOException {
        Socket socket = endpoint.sockets().createSocket();
        try {
            if (socket instanceof SSLSocket tls) {
                // An SSLSocket checks only that a trusted key signed the certificate; this also
                // checks that it was issued to the host we meant to reach (its SAN), as HTTPS does.
                SSLParameters p = tls.getSSLParameters();
                p.setEndpointIdentificationAlgorithm("HTTPS");
                tls.setSSLParameters(p);
            }
            socket.connect(new InetSocketAddress(endpoint.host(), endpoint.port()), timeoutMs);
            socket.setTcpNoDelay(true);
            socket.setSoTimeout(timeoutMs);
            return new SocketConnection(socket, endpoint.writes());
        } catch (IOException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    @Override
    int readSome(byte[] into) throws IOException {
        return in.read(into);
    }

    @Override
    void setReadTimeoutMs(int ms) throws IOException {
        socket.setSoTimeout(ms);
    }

    @Override
    synchronized void send(String line) throws IOException {
        byte[] bytes = encode(line);
        long atNs = writes.nowNs();
        out.write(bytes);
        out.flush();
        writes.written(bytes, 0, bytes.length, atNs);
    }

    @Override
    boolean canTrySend() {
        return false;
    }

    @Override
    boolean trySend(String line) {
        throw new UnsupportedOperationException("a blocking (TLS) connection has no trySend");
    }

    @Override
    boolean flushBacklog() {
        return true; // send() writes whole lines: nothing is ever left over
    }

    @Override
    int backlogBytes() {
        return 0;
    }

    @Override
    void awaitWritable(long timeoutMs) {
        throw new UnsupportedOperationException("a blocking (TLS) connection is written with send()");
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
