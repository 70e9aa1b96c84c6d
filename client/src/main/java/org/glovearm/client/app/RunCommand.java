// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

/** {@code run}: what the client does without a sub-command. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = "Capture, track the glove and send (x,y,z) to the arm and/or the server (the default).")
final class RunCommand implements Callable<Integer> {
    @Mixin
    SourceOptions source;

    @Mixin
    RunOptions run;

    @Override
    public Integer call() throws Exception {
        return new ClientRun(run.apply(source.resolve()), run, System.out, System.err).execute();
    }
}
