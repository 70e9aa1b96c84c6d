package org.glovearm.client.app;

import java.util.logging.Level;
import org.glovearm.protocol.console.ConsoleLog;
import org.glovearm.protocol.console.Versions;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.util.concurrent.Callable;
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
        cl.setExecutionExceptionHandler((e, line, parsed) -> {
            if (e instanceof IllegalArgumentException || e instanceof java.io.IOException
                    || e instanceof IllegalStateException) {
                line.getErr().println("glovearm-client: " + plainMessage(e));
                return 2;
            }
            throw e;
        });
        return cl;
    }

    /**
     * The user's mistake in one line. A file the system refused carries only its path as message
     * (java.nio's NoSuchFileException), which alone says nothing about what went wrong.
     */
    static String plainMessage(Exception e) {
        if (e instanceof NoSuchFileException f) {
            return f.getFile() + ": no such file or folder";
        }
        if (e instanceof AccessDeniedException f) {
            return f.getFile() + ": permission denied";
        }
        if (e instanceof FileAlreadyExistsException f) {
            return f.getFile() + ": exists and is not a folder"; // what Files.createDirectories means by it
        }
        if (e instanceof FileSystemException f && f.getReason() == null) {
            return f.getFile() + ": cannot be used (" + e.getClass().getSimpleName() + ")";
        }
        return e.getMessage() == null ? e.toString() : e.getMessage();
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
