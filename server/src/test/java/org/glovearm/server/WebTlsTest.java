// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.WebSocket;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.web.WebConfig;
import org.glovearm.server.web.WebServer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The web app over TLS: a GloveServer with a key store serves the page over https and the
 * WebSocket over wss with the same certificate. Lives beside {@link TlsTest} to make its
 * certificate the same documented way.
 */
@Timeout(60)
class WebTlsTest {
    @TempDir
    Path dir;

    @Test
    void aTlsServerServesThePageAndTheWebSocketOverTls() throws Exception {
        TlsTestSupport.Keys keys = TlsTestSupport.keys(dir);
        ServerConfig config = TlsTestSupport.config(dir, keys).build();
        try (GloveServer glove = GloveServer.start(config);
                WebServer web = WebServer.start(glove, WebConfig.of(InetAddress.getLoopbackAddress(), 0))) {
            assertEquals(URI.create("https://127.0.0.1:" + web.port() + "/"), web.pageUri());
            HttpClient https = HttpClient.newBuilder().sslContext(keys.trusting()).build();
            HttpResponse<String> page = https.send(HttpRequest.newBuilder(web.pageUri()).build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(200, page.statusCode());
            assertTrue(page.body().contains("glovearm"));

            CompletableFuture<String> first = new CompletableFuture<>();
            WebSocket ws = https.newWebSocketBuilder().buildAsync(URI.create("wss://127.0.0.1:" + web.port() + "/ws"),
                    new WebSocket.Listener() {
                        @Override
                        public CompletionStage<?> onText(WebSocket w, CharSequence data, boolean last) {
                            first.complete(data.toString());
                            return null;
                        }
                    }).get(5, TimeUnit.SECONDS);
            ws.sendText("hello v=1 role=observer name=phone token=" + glove.tokens().of(Role.OBSERVER), true);
            assertEquals("welcome v=1 name=phone role=observer idle_ms=60000", first.get(5, TimeUnit.SECONDS));
            ws.abort();

            HttpClient untrusting = HttpClient.newHttpClient();
            assertThrows(IOException.class, () -> untrusting.send(HttpRequest.newBuilder(web.pageUri()).build(),
                    HttpResponse.BodyHandlers.ofString()));
        }
    }
}
