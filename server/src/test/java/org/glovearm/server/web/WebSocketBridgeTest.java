// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.WebSocketHandshakeException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.ExecutionException;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.LineClient;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The web app's HTTP and WebSocket side against the real server on loopback, no browser.
 *
 * <p>Real time: the server runs on loopback sockets with its own threads on the real clock, so
 * the waits here poll for what those threads do; their bounds only catch a hang.
 */
@Timeout(30)
class WebSocketBridgeTest {
    @TempDir
    Path dir;

    private static String hello(WebTestServers s, Role role, String name) {
        return "hello v=1 role=" + role.wireName() + " name=" + name + " token=" + s.glove.tokens().of(role);
    }

    private static WsClient admitted(WebTestServers s, Role role, String name) throws Exception {
        StringBuilder first = new StringBuilder();
        WsClient c = WsClient.hello(s.wsUri(), hello(s, role, name), first);
        assertEquals("welcome v=1 name=" + name + " role=" + role.wireName() + " idle_ms=60000", first.toString());
        return c;
    }

    private static HttpResponse<String> http(WebTestServers s, String method, String path) throws Exception {
        HttpRequest request = HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + s.web.port() + path))
                .method(method, HttpRequest.BodyPublishers.noBody()).build();
        return HttpClient.newHttpClient().send(request, HttpResponse.BodyHandlers.ofString());
    }

    @Test
    void servesOnlyThePagesFilesWithAStrictPolicy() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir)) {
            HttpResponse<String> page = http(s, "GET", "/");
            assertEquals(200, page.statusCode());
            assertEquals("text/html; charset=utf-8", page.headers().firstValue("content-type").orElse(""));
            assertTrue(page.headers().firstValue("content-security-policy").orElse("").contains("script-src 'self'"));
            assertTrue(page.body().contains("<script src=\"app.js\""), page.body());
            assertEquals(200, http(s, "GET", "/app.js").statusCode());
            assertEquals(200, http(s, "GET", "/arm-view.js").statusCode());
            assertEquals(404, http(s, "GET", "/tokens.properties").statusCode());
            assertEquals(404, http(s, "GET", "/web/app.js").statusCode());
            assertFalse(http(s, "GET", "/%2e%2e/%2e%2e/etc/passwd").statusCode() == 200);
            assertEquals(405, http(s, "POST", "/").statusCode());
        }
    }

    @Test
    void aControllerOnTheWebSocketCommandsATcpArm() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir);
                LineClient arm = LineClient.hello(s.glove, Role.ARM, "arm1", "glove");
                WsClient phone = admitted(s, Role.CONTROLLER, "phone")) {
            phone.send("send arm1 (10,20,30)");
            assertTrue(arm.awaitLine("cmd phone (10,20,30)", 5_000));
            phone.send("send nobody (10,20,30)");
            assertTrue(phone.next().startsWith("error:15 "));
        }
    }

    @Test
    void anObserverOnTheWebSocketSeesTcpSourcesAndTheStatusAsOneMessage() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir);
                LineClient glove = LineClient.hello(s.glove, Role.SOURCE, "glove", null);
                WsClient phone = admitted(s, Role.OBSERVER, "phone")) {
            glove.send("(90,45,120)");
            assertEquals("cmd glove (90,45,120)", phone.nextStartingWith("cmd "));
            phone.send("status");
            String block = phone.nextStartingWith("begin status");
            String[] lines = block.split("\n");
            assertEquals("begin status 2", lines[0]);
            assertEquals("end status", lines[lines.length - 1]);
            assertTrue(block.contains("client name=phone role=observer"), block);
        }
    }

    @Test
    void aSourceOnTheWebSocketDrivesTheArmsThatFollowIt() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir);
                LineClient arm = LineClient.hello(s.glove, Role.ARM, "arm1", "webglove");
                WsClient glove = admitted(s, Role.SOURCE, "webglove")) {
            glove.send("(1,2,3)");
            assertTrue(arm.awaitLine("cmd webglove (1,2,3)", 5_000));
        }
    }

    @Test
    void aControllerOnTheWebSocketRecordsAndReplaysToATcpArm() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir);
                LineClient arm = LineClient.hello(s.glove, Role.ARM, "arm1", "glove");
                LineClient glove = LineClient.hello(s.glove, Role.SOURCE, "glove", null);
                WsClient phone = admitted(s, Role.CONTROLLER, "phone")) {
            phone.send("record start glove take1");
            assertEquals("ok record take1", phone.next());
            glove.send("(1,2,3)");
            glove.send("(4,5,6)");
            assertTrue(arm.awaitLine("cmd glove (4,5,6)", 5_000));
            // The hub routes before it records: wait for the file, not the arm, before stopping.
            assertTrue(waitUntil(() -> recordedLines(s, "take1") == 2, 5_000));
            phone.send("record stop glove");
            assertEquals("ok record-stop take1 lines=2", phone.next());
            phone.send("recordings");
            assertTrue(phone.next().startsWith("begin recordings 1\nrecording name=take1 lines=2 duration_ms="));
            phone.send("replay take1 arm1");
            assertTrue(phone.next().startsWith("ok replay take1 arm1 lines=2 duration_ms="));
            // An arm keeps only the newest command per sender, so the replay's last step is what
            // it is sure to get; the first may be replaced before it is written.
            assertTrue(arm.awaitLine("cmd take1 (4,5,6)", 5_000));
        }
    }

    @Test
    void aWrongTokenIsRefusedAndTheSocketClosed() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir)) {
            StringBuilder first = new StringBuilder();
            try (WsClient c = WsClient.hello(s.wsUri(), "hello v=1 role=controller name=x token=guessed", first)) {
                assertEquals("error:12 wrong token for role controller", first.toString());
                assertEquals(1000, c.awaitClose());
            }
            try (WsClient c = WsClient.hello(s.wsUri(), "hello v=1 role=controller name=x", first.delete(0, first.length()))) {
                assertEquals("error:12 no token for role controller", first.toString());
                assertEquals(1000, c.awaitClose());
            }
        }
    }

    @Test
    void anythingButHelloFirstIsRefused() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir); WsClient c = WsClient.open(s.wsUri())) {
            c.send("(90,90,90)");
            assertTrue(c.next().startsWith("error:11 first line must be 'hello"));
            assertEquals(1000, c.awaitClose());
        }
    }

    @Test
    void badLinesGetTheirErrorAndTheSessionCarriesOn() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir); WsClient c = admitted(s, Role.SOURCE, "glove")) {
            c.send("(1,2)");
            assertTrue(c.next().startsWith("error:1 "));
            c.send("(200,1,1)");
            assertTrue(c.next().startsWith("error:2 "));
            c.send("jump");
            assertEquals("error:4 unknown command 'jump'", c.next());
            c.send("ping\nping");
            assertEquals("error:1 one line per message, without CR or LF", c.next());
            c.sendBinary("(1,2,3)".getBytes(StandardCharsets.US_ASCII));
            assertEquals("error:1 binary messages are not part of the protocol; send text lines", c.next());
            c.send("p".repeat(300));
            assertEquals("error:3 300 characters, at most 256", c.next());
            c.send("\u00e9\u0000\u202e");
            assertTrue(c.next().startsWith("error:4 unknown command '\\x"));
            c.send("ping");
            assertEquals("pong", c.next());
        }
    }

    @Test
    void aMessageOverTheHardCapEndsTheSocketWith1009() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir); WsClient c = admitted(s, Role.SOURCE, "glove")) {
            c.send("x".repeat(5000));
            assertEquals(1009, c.awaitClose());
            assertTrue(waitUntil(() -> s.glove.status().isEmpty(), 3_000), "the source left the hub");
        }
    }

    @Test
    void aClientThatKeepsSendingGarbageIsDisconnected() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir); WsClient c = admitted(s, Role.SOURCE, "glove")) {
            String last = "";
            for (int i = 0; i < 12 && !last.startsWith("error:18"); i++) {
                c.send("garbage" + i);
                last = c.next();
            }
            assertTrue(last.startsWith("error:18 too many bad lines"), last);
            assertEquals(1000, c.awaitClose());
        }
    }

    @Test
    void silentClientsHitTheHandshakeAndIdleDeadlines() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir, b -> b.handshakeTimeoutMs(300).idleTimeoutMs(600), w -> w);
                WsClient mute = WsClient.open(s.wsUri())) {
            assertEquals("error:11 no complete line for 300 ms", mute.next());
            assertEquals(1000, mute.awaitClose());
            StringBuilder first = new StringBuilder();
            try (WsClient idle = WsClient.hello(s.wsUri(), hello(s, Role.OBSERVER, "idle"), first)) {
                assertTrue(first.toString().startsWith("welcome "), first.toString());
                assertEquals("error:17 no complete line for 600 ms", idle.next());
                assertEquals(1000, idle.awaitClose());
            }
        }
    }

    @Test
    void invalidUtf8AndUnmaskedFramesAreProtocolErrors() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir)) {
            try (RawWs raw = RawWs.connect(s.web.port())) {
                raw.frame(RawWs.TEXT, new byte[] {'(', (byte) 0xc3, (byte) 0x28, ')'}, true);
                assertEquals(1007, raw.awaitClose());
            }
            try (RawWs raw = RawWs.connect(s.web.port())) {
                raw.frame(RawWs.TEXT, "ping".getBytes(StandardCharsets.US_ASCII), false);
                assertEquals(1002, raw.awaitClose());
            }
        }
    }

    @Test
    void aPeerVanishingMidFrameLeavesTheHubAndOthersCarryOn() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir);
                LineClient arm = LineClient.hello(s.glove, Role.ARM, "arm1", "glove")) {
            RawWs raw = RawWs.connect(s.web.port());
            raw.text(hello(s, Role.SOURCE, "glove"));
            assertTrue(raw.read().text().startsWith("welcome v=1 name=glove role=source"));
            raw.text("(5,6,7)");
            assertTrue(arm.awaitLine("cmd glove (5,6,7)", 5_000));
            raw.partialFrame(RawWs.TEXT, "(8,9,10)".getBytes(StandardCharsets.US_ASCII), 5);
            raw.reset();
            assertTrue(waitUntil(() -> s.glove.status().stream().noneMatch(c -> c.name().equals("glove")), 5_000),
                    "the vanished source left the hub");
            assertTrue(waitUntil(() -> s.web.openWebSockets() == 0, 5_000));
            try (WsClient again = admitted(s, Role.SOURCE, "glove")) {
                again.send("(11,12,13)");
                assertTrue(arm.awaitLine("cmd glove (11,12,13)", 5_000));
            }
        }
    }

    @Test
    void upgradesBeyondTheCapAreRefusedWith503() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir, b -> b, w -> w.withMaxClients(1));
                WsClient first = admitted(s, Role.OBSERVER, "one")) {
            ExecutionException e = assertThrows(ExecutionException.class, () -> WsClient.open(s.wsUri()));
            assertTrue(e.getCause() instanceof WebSocketHandshakeException, e.toString());
            assertEquals(503, ((WebSocketHandshakeException) e.getCause()).getResponse().statusCode());
            first.send("ping");
            assertEquals("pong", first.next());
        }
    }

    @Test
    void serverShutdownSaysSoOnTheWebSocket() throws Exception {
        try (WebTestServers s = WebTestServers.start(dir); WsClient c = admitted(s, Role.OBSERVER, "phone")) {
            // The hub queues the welcome just before it lists the session; a reply to a later line
            // proves the session is listed, so shutdown cannot miss it.
            c.send("ping");
            assertEquals("pong", c.next());
            s.glove.close();
            assertEquals("error:19 server shutting down", c.next());
            assertEquals(1000, c.awaitClose());
        }
    }

    /** Command lines in a recording file (its header not counted). */
    private static long recordedLines(WebTestServers s, String name) throws IOException {
        try (var files = Files.walk(s.glove.dataDir())) {
            Path file = files.filter(p -> p.getFileName().toString().startsWith(name + ".")).findFirst().orElse(null);
            return file == null ? -1 : Files.readAllLines(file).size() - 1;
        }
    }

    private interface Condition {
        boolean holds() throws IOException;
    }

    private static boolean waitUntil(Condition c, long ms) throws IOException, InterruptedException {
        long deadline = System.nanoTime() + ms * 1_000_000;
        while (System.nanoTime() < deadline) {
            if (c.holds()) {
                return true;
            }
            Thread.sleep(20);
        }
        return c.holds();
    }
}
