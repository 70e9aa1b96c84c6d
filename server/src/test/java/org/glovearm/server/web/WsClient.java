// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.WebSocket;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

/** A well-behaved WebSocket client (the JDK's): collects whole text messages and the close code. */
final class WsClient implements WebSocket.Listener, AutoCloseable {
    static final long WAIT_MS = 5_000;
    private final BlockingQueue<String> messages = new LinkedBlockingQueue<>();
    private final CompletableFuture<Integer> closeCode = new CompletableFuture<>();
    private final StringBuilder partial = new StringBuilder();
    private final WebSocket ws;

    private WsClient(URI uri, HttpClient http) throws Exception {
        ws = http.newWebSocketBuilder().connectTimeout(Duration.ofSeconds(5))
                .buildAsync(uri, this).get(WAIT_MS, TimeUnit.MILLISECONDS);
    }

    static WsClient open(URI uri) throws Exception {
        return new WsClient(uri, HttpClient.newHttpClient());
    }

    /** Opens through {@code http}, e.g. one whose SSL context trusts a test certificate. */
    static WsClient open(URI uri, HttpClient http) throws Exception {
        return new WsClient(uri, http);
    }

    /** Opens, says hello and returns the first reply (the welcome or the refusal). */
    static WsClient hello(URI uri, String helloLine, StringBuilder firstReply) throws Exception {
        WsClient c = open(uri);
        c.send(helloLine);
        firstReply.append(c.next());
        return c;
    }

    void send(String text) throws Exception {
        ws.sendText(text, true).get(WAIT_MS, TimeUnit.MILLISECONDS);
    }

    void sendBinary(byte[] bytes) throws Exception {
        ws.sendBinary(ByteBuffer.wrap(bytes), true).get(WAIT_MS, TimeUnit.MILLISECONDS);
    }

    /** The next whole message; fails the test when none comes in time. */
    String next() throws InterruptedException {
        String m = messages.poll(WAIT_MS, TimeUnit.MILLISECONDS);
        if (m == null) {
            throw new AssertionError("no message within " + WAIT_MS + " ms");
        }
        return m;
    }

    /** The next message that starts with {@code prefix}, skipping others. */
    String nextStartingWith(String prefix) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(WAIT_MS);
        while (System.nanoTime() < deadline) {
            String m = messages.poll(Math.max(1, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (m != null && m.startsWith(prefix)) {
                return m;
            }
        }
        throw new AssertionError("no message starting with '" + prefix + "' within " + WAIT_MS + " ms");
    }

    /** The close code the server sent, waiting for it. */
    int awaitClose() throws Exception {
        return closeCode.get(WAIT_MS, TimeUnit.MILLISECONDS);
    }

    @Override
    public CompletionStage<?> onText(WebSocket webSocket, CharSequence data, boolean last) {
        partial.append(data);
        if (last) {
            messages.add(partial.toString());
            partial.setLength(0);
        }
        webSocket.request(1);
        return null;
    }

    @Override
    public CompletionStage<?> onClose(WebSocket webSocket, int statusCode, String reason) {
        closeCode.complete(statusCode);
        return null;
    }

    @Override
    public void onError(WebSocket webSocket, Throwable error) {
        closeCode.complete(-1);
    }

    @Override
    public void close() {
        ws.abort();
    }
}
