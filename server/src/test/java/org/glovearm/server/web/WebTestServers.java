// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.URI;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.function.UnaryOperator;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;

/** The real GloveServer and its web app on 127.0.0.1, ephemeral ports, fresh tokens; closes both. */
final class WebTestServers implements AutoCloseable {
    final GloveServer glove;
    final WebServer web;

    private WebTestServers(GloveServer glove, WebServer web) {
        this.glove = glove;
        this.web = web;
    }

    static WebTestServers start(Path dataDir) throws IOException {
        return start(dataDir, b -> b, c -> c);
    }

    static WebTestServers start(Path dataDir, UnaryOperator<ServerConfig.Builder> server,
            UnaryOperator<WebConfig> web) throws IOException {
        ServerConfig.Builder b = ServerConfig.builder(dataDir)
                .tokens(Tokens.generate(new SecureRandom()))
                .announce(new PrintStream(new ByteArrayOutputStream()))
                .closeGraceMs(500);
        GloveServer glove = GloveServer.start(server.apply(b).build());
        try {
            return new WebTestServers(glove, WebServer.start(glove,
                    web.apply(WebConfig.of(InetAddress.getLoopbackAddress(), 0))));
        } catch (IOException | RuntimeException e) {
            glove.close();
            throw e;
        }
    }

    URI wsUri() {
        return URI.create("ws://127.0.0.1:" + web.port() + "/ws");
    }

    @Override
    public void close() {
        glove.close();
        web.close();
    }
}
