// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.util.logging.Level;
import org.glovearm.protocol.console.ConsoleLog;
import org.glovearm.protocol.console.Versions;
import java.util.concurrent.Callable;
import org.glovearm.cli.PlainErrors;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

/**
 * The glove client's command line: {@code run} (the default: frames in, {@code (x,y,z)} out to
 * the serial arm and the server), {@code follow} (a remote arm driven through the server by a glove
 * elsewhere), {@code calibrate} and {@code doctor}. Settings come from
 * defaults, then a config file, then the options given (docs/architecture.md, "Client application").
 */
@Command(name = "glovearm-client", mixinStandardHelpOptions = true, versionProvider = ClientMain.Version.class,
        subcommands = {RunCommand.class, FollowCommand.class, CalibrateCommand.class, DoctorCommand.class,
            CommandLine.HelpCommand.class},
        description = {"Track the IR glove with a camera (or in a video) and drive the arm with (x,y,z) commands.",
            "Without a sub-command, runs `run`. Options in [brackets] name the config key they override."})
public final class ClientMain implements Callable<Integer> {
    @Mixin
    SourceOptions source;

    @Mixin
    RunOptions run;

    public static void main(String[] args) {
        ConsoleLog.install("client", ConsoleLog.NORMAL); // -v and --quiet change the level once parsed
        System.exit(commandLine().execute(args));
    }

    /** The command line with its sub-commands; errors in the settings are printed as one plain line. */
    static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new ClientMain());
        cl.setExecutionStrategy(ClientMain::refuseOptionsBeforeASubcommand);
        cl.setExecutionExceptionHandler(PlainErrors.handler("glovearm-client", PlainErrors::plainMessage,
                IllegalArgumentException.class, IOException.class, IllegalStateException.class));
        return cl;
    }

    /**
     * Picocli runs only the sub-command, with its own options: those written before its name
     * (`glovearm-client --config F doctor`) would be dropped without a word, so they are refused.
     */
    private static int refuseOptionsBeforeASubcommand(CommandLine.ParseResult parsed) {
        if (parsed.hasSubcommand()) {
            for (CommandLine.Model.OptionSpec o : parsed.matchedOptions()) {
                if (!o.usageHelp() && !o.versionHelp()) {
                    throw new CommandLine.ParameterException(parsed.commandSpec().commandLine(),
                            o.longestName() + " must come after the sub-command: glovearm-client "
                                    + parsed.subcommand().commandSpec().name() + " " + o.longestName() + " ...");
                }
            }
        }
        Level before = ConsoleLog.level(); // -v and --quiet last as long as the command (tests run many)
        try {
            return new CommandLine.RunLast().execute(parsed);
        } finally {
            ConsoleLog.level(before);
        }
    }

    @Override
    public Integer call() throws Exception {
        return new ClientRun(run.apply(source.resolve()), run, System.out, System.err).execute();
    }

    /** The version of the jar (its manifest), Java and OpenCV's Java API. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {Versions.of("client", ClientMain.class),
                "Java " + System.getProperty("java.version") + " on " + System.getProperty("os.arch")};
        }
    }
}
