// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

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

    @Option(names = "--token", description = "This client's token from the server's tokens.properties: the source token for run, the arm token for follow. [server.token]")
    String token;

    /** These options over {@code c}. */
    ClientConfig apply(ClientConfig c) {
        c.override("serial.port", serialPath).override("serial.baud", baud).override("arm.servos", servos)
                .override("server.name", name)
                .override("server.token", token);
        if (server != null) {
            int colon = server.lastIndexOf(':');
            if (colon < 1 || colon == server.length() - 1) {
                throw new IllegalArgumentException("--server wants HOST:PORT, got " + server);
            }
            c.override("server.host", server.substring(0, colon)).override("server.port", server.substring(colon + 1));
        }
        return c;
    }
}
