// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code follow}: a remote arm, driven through the server by a glove client elsewhere. */
@Command(name = "follow", mixinStandardHelpOptions = true,
        description = {"Drive this board's arm from a glove elsewhere: connect to the server as an arm, take the"
                + " commands it routes from one glove client (--source) and send them to the serial arm. A"
                + " controller's Stop at the server halts the board. No camera.",
            "Runs until stopped (Ctrl-C, or SIGTERM from systemd)."})
final class FollowCommand implements Callable<Integer> {
    @Mixin
    ConfigOptions file;

    @Mixin
    LinkOptions links;

    @Option(names = "--source", paramLabel = "NAME", description = "The glove client to follow (its --name on the server). [follow.source, default glove]")
    String source;

    @Override
    public Integer call() throws Exception {
        // server.name is the glove's name in the installed config: an arm has a name of its own.
        ClientConfig config = links.apply(file.load()).override("follow.source", source)
                .override("follow.name", links.name);
        return new FollowRun(config, System.out).execute();
    }
}
