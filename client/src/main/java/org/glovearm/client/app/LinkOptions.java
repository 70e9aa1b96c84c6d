// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import picocli.CommandLine.Option;

/**
 * The options of the client's two links, shared by {@code run} (the glove: publishes to the
 * server as a source) and {@code follow} (a remote arm: takes a source's commands from the server
 * as an arm). Left out, each keeps the config's value.
 */
public final class LinkOptions {
    @Option(names = "--serial", paramLabel = "PORT", description = "Serial device of the arm's board (/dev/ttyACM0, or a pty). [serial.port]")
    String serialPath;

    @Option(names = "--baud", description = "Serial speed, bps. [serial.baud, default 9600]")
    Integer baud;

    @Option(names = "--servos", paramLabel = "N", description = "Servos the arm is sent: 3, the paper's (x,y,z), leaving wrist and claw where they are; or 5, the line (x,y,z,w,g) with wrist and claw. [arm.servos, default 3]")
    Integer servos;

    @Option(names = "--server", paramLabel = "HOST:PORT", description = "The glovearm server. [server.host, server.port]")
    String server;

    @Option(names = "--name", description = "This client's name on the server. [server.name, default glove; for follow: follow.name, default arm]")
    String name;

    /** The variable a service or a shell can hand the token in, out of the command line. */
    static final String TOKEN_ENV = "GLOVEARM_TOKEN";

    @Option(names = "--token", description = "This client's token from the server's tokens.properties: the source token for run, the arm token for follow. Shows in `ps`: prefer --token-file, " + TOKEN_ENV + " or the config file. [server.token]")
    String token;

    @Option(names = "--token-file", paramLabel = "FILE", description = "Read the token from the first line of FILE (keep it chmod 600), so it does not show in `ps`. Without --token or --token-file, the environment variable " + TOKEN_ENV + " is used if set, else server.token.")
    Path tokenFile;

    /** The environment, read for {@value #TOKEN_ENV}; tests put their own. */
    Map<String, String> environment = System.getenv();

    /** These options over {@code c}. */
    ClientConfig apply(ClientConfig c) throws IOException {
        c.override("serial.port", serialPath).override("serial.baud", baud).override("arm.servos", servos)
                .override("server.name", name);
        if (token != null && tokenFile != null) {
            throw new IllegalArgumentException("give --token or --token-file, not both");
        }
        if (token != null) {
            c.override("server.token", token);
        } else if (tokenFile != null) {
            c.override("server.token", firstLine(tokenFile), tokenFile.toString());
        } else if (environment.get(TOKEN_ENV) != null && !environment.get(TOKEN_ENV).isBlank()) {
            c.override("server.token", environment.get(TOKEN_ENV).strip(), "environment " + TOKEN_ENV);
        }
        if (server != null) {
            int colon = server.lastIndexOf(':');
            if (colon < 1 || colon == server.length() - 1) {
                throw new IllegalArgumentException("--server wants HOST:PORT, got " + server);
            }
            c.override("server.host", server.substring(0, colon)).override("server.port", server.substring(colon + 1));
        }
        return c;
    }

    /** The token in {@code file}: its first line, trimmed; an empty file is a mistake, not "no token". */
    private static String firstLine(Path file) throws IOException {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (java.nio.charset.MalformedInputException e) {
            throw new IOException("--token-file " + file + ": not text", e);
        }
        if (text.startsWith("\uFEFF")) {
            text = text.substring(1);
        }
        String line = text.lines().findFirst().orElse("").strip();
        if (line.isEmpty()) {
            throw new IOException("--token-file " + file + ": the first line is empty");
        }
        return line;
    }
}
