// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.Closeable;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.net.StandardSocketOptions;
import java.net.UnknownHostException;
import java.nio.ByteBuffer;
import java.nio.channels.AsynchronousCloseException;
import java.nio.channels.ClosedSelectorException;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;

/**
 * A plain TCP server connection on a non-blocking {@link SocketChannel}: connected (with a
 * timeout) in blocking mode, then switched to non-blocking before the greeting. Reads wait on a
 * selector of their own with the read timeout; {@link #trySend} hands a line to the kernel
 * without ever waiting, so {@link ServerLink#submit} can write on the capture thread. When the
 * kernel takes only part of a line, the rest waits in a one-line backlog and no other line is
 * written until it is gone; the link's thread finishes it ({@link #awaitWritable} on a second
 * selector, then {@link #flushBacklog}).
 *
 * <p>The channel is interruptible: a thread interrupted while it writes closes the connection
 * (the link then reconnects and resends its last command).
 */
final class ChannelConnection extends ServerConnection {
    private static final ByteBuffer EMPTY = ByteBuffer.allocate(0);

    private final SocketChannel channel;
    /** Used by the reader thread only. */
    private final Selector readable;
    /** Used by one waiting writer at a time (the link's thread, or a blocking send). */
    private final Selector writable;
    private final WriteListener writes;
    private volatile int timeoutMs;
    /** The rest of a partly written line; guarded by this. */
    private ByteBuffer backlog = EMPTY;

    private ChannelConnection(SocketChannel channel, WriteListener writes, int timeoutMs) throws IOException {
        this.channel = channel;
        this.writes = writes;
        this.timeoutMs = timeoutMs;
        this.readable = Selector.open();
        Selector w = null;
        try {
            w = Selector.open();
            channel.register(readable, SelectionKey.OP_READ);
            // Interest in writing stays on: this selector is only waited on when the kernel refused bytes.
            channel.register(w, SelectionKey.OP_WRITE);
        } catch (IOException | RuntimeException e) {
            closeQuietly(readable);
            if (w != null) {
                closeQuietly(w);
            }
            throw e;
        }
        this.writable = w;
    }

    static ChannelConnection connect(ServerEndpoint endpoint, int timeoutMs) throws IOException {
        InetSocketAddress address = new InetSocketAddress(endpoint.host(), endpoint.port());
        if (address.isUnresolved()) {
            throw new UnknownHostException(endpoint.host());
        }
        SocketChannel channel = SocketChannel.open();
        try {
            channel.setOption(StandardSocketOptions.TCP_NODELAY, true);
            channel.socket().connect(address, timeoutMs);
            channel.configureBlocking(false);
            return new ChannelConnection(channel, endpoint.writes(), timeoutMs);
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
    }

    @Override
    int readSome(byte[] into) throws IOException {
        ByteBuffer target = ByteBuffer.wrap(into);
        long deadlineNs = System.nanoTime() + timeoutMs * 1_000_000L;
        while (true) {
            int n = channel.read(target);
            if (n != 0) {
                return n;
            }
            if (!await(readable, deadlineNs)) {
                throw new SocketTimeoutException("no bytes from the server for " + timeoutMs + " ms");
            }
        }
    }

    @Override
    void setReadTimeoutMs(int ms) {
        if (ms <= 0) {
            throw new IllegalArgumentException("a read timeout must be positive, not " + ms);
        }
        timeoutMs = ms;
    }

    @Override
    synchronized void send(String line) throws IOException {
        long deadlineNs = System.nanoTime() + timeoutMs * 1_000_000L;
        while (!flushBacklog() || !trySend(line)) {
            awaitUntil(deadlineNs);
        }
        while (!flushBacklog()) {
            awaitUntil(deadlineNs);
        }
    }

    private void awaitUntil(long deadlineNs) throws IOException {
        if (!await(writable, deadlineNs)) {
            throw new SocketTimeoutException("the server took no bytes for " + timeoutMs + " ms");
        }
    }

    @Override
    boolean canTrySend() {
        return true;
    }

    @Override
    synchronized boolean trySend(String line) throws IOException {
        if (backlog.hasRemaining()) {
            return false;
        }
        ByteBuffer bytes = ByteBuffer.wrap(encode(line));
        long atNs = writes.nowNs();
        channel.write(bytes);
        if (bytes.position() == 0) {
            return false;
        }
        writes.written(bytes.array(), 0, bytes.limit(), atNs);
        if (bytes.hasRemaining()) {
            backlog = bytes;
        }
        return true;
    }

    @Override
    synchronized boolean flushBacklog() throws IOException {
        if (backlog.hasRemaining()) {
            channel.write(backlog);
        }
        return !backlog.hasRemaining();
    }

    @Override
    synchronized int backlogBytes() {
        return backlog.remaining();
    }

    @Override
    void awaitWritable(long waitMs) throws IOException {
        await(writable, System.nanoTime() + waitMs * 1_000_000L);
    }

    /**
     * Waits on {@code selector} until its key is ready (true) or the deadline passes (false). The
     * deadlines of this class are the kernel's waits (a selector's timeout), so they are on the
     * system's monotonic clock, not an injected one: a stepped clock cannot wake a selector. The
     * link's own timing (back-off, pings) is on the injected clock.
     * A closed connection ends the wait with {@link AsynchronousCloseException}, an interrupt
     * with {@link InterruptedIOException}.
     */
    private boolean await(Selector selector, long deadlineNs) throws IOException {
        try {
            while (true) {
                long leftMs = Math.max(0, (deadlineNs - System.nanoTime() + 999_999) / 1_000_000);
                if (leftMs == 0) {
                    return false;
                }
                int ready = selector.select(leftMs);
                selector.selectedKeys().clear();
                if (!channel.isOpen()) {
                    throw new AsynchronousCloseException();
                }
                if (Thread.currentThread().isInterrupted()) {
                    throw new InterruptedIOException("interrupted waiting for the server");
                }
                if (ready > 0) {
                    return true;
                }
            }
        } catch (ClosedSelectorException e) {
            throw new AsynchronousCloseException();
        }
    }

    /** Closing the selectors wakes a waiting reader or writer and releases the channel's socket. */
    @Override
    public void close() {
        closeQuietly(channel);
        closeQuietly(readable);
        closeQuietly(writable);
    }

    private static void closeQuietly(Closeable c) {
        try {
            c.close();
        } catch (IOException ignored) {
            // Closing a broken connection has nothing left to report.
        }
    }
}
