package org.glovearm.server;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.security.SecureRandom;
import org.glovearm.server.auth.Tokens;

/** Starts servers on 127.0.0.1 with an ephemeral port and fixed test tokens. */
final class ServerTestSupport {
    private ServerTestSupport() {
    }

    static ServerConfig.Builder config(Path dir) {
        return ServerConfig.builder(dir)
                .tokens(Tokens.generate(new SecureRandom()))
                .announce(new PrintStream(new ByteArrayOutputStream()))
                .closeGraceMs(500);
    }

    static GloveServer start(Path dir) throws IOException {
        return GloveServer.start(config(dir).build());
    }
}
