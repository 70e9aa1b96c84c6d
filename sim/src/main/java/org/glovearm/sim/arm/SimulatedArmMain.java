// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.arm;

import org.glovearm.protocol.console.ConsoleLog;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * Runs a {@link SimulatedArm} behind a serial device file, typically one end of a pty pair made by
 * {@code socat}: the client opens the other end as if it were the board. Prints each accepted
 * command and, on exit (end of input or SIGTERM), a one-line summary.
 */
@Command(name = "glovearm-sim-arm", mixinStandardHelpOptions = true, versionProvider = SimulatedArmMain.Version.class,
        description = "A simulated arm answering the (x,y,z) serial protocol on a tty or pty.")
public final class SimulatedArmMain implements Callable<Integer> {
    @Option(names = "--port", required = true, description = "Serial device (pty) to serve.")
    private Path port;

    @Option(names = "--quiet", description = "Do not print each command.")
    private boolean quiet;

    public static void main(String[] args) {
        ConsoleLog.install("sim-arm", ConsoleLog.NORMAL);
        System.exit(commandLine().execute(args));
    }

    /** The command line; a port that is not there is one plain line and status 2. */
    static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new SimulatedArmMain());
        cl.setExecutionExceptionHandler((e, line, parsed) -> {
            if (e instanceof IOException) {
                line.getErr().println("glovearm-sim-arm: " + e.getMessage());
                return 2;
            }
            throw e;
        });
        return cl;
    }

    @Override
    public Integer call() throws IOException {
        if (!Files.exists(port)) {
            throw new IOException(port + " does not exist: make a pty pair first, e.g. socat pty,raw,echo=0,link="
                    + port + " pty,raw,echo=0,link=/tmp/pty-client & (the client then uses --serial /tmp/pty-client)");
        }
        long startNs = System.nanoTime();
        try (InputStream in = new FileInputStream(port.toFile());
             OutputStream out = new FileOutputStream(port.toFile())) {
            SimulatedArm arm = new SimulatedArm(() -> (System.nanoTime() - startNs) / 1_000_000);
            Runtime.getRuntime().addShutdownHook(new Thread(() -> summarise(arm), "sim-arm-summary"));
            System.out.println("sim-arm: serving " + port);
            arm.reset("power", out); // the board's banner, as after power-up
            byte[] buffer = new byte[256];
            int seen = 0;
            int n;
            while ((n = in.read(buffer)) >= 0) {
                arm.receive(buffer, 0, n, out);
                if (!quiet) {
                    List<SimulatedArm.Received> all = arm.received();
                    for (; seen < all.size(); seen++) {
                        System.out.println("sim-arm: " + all.get(seen).command());
                    }
                }
            }
        }
        return 0;
    }

    private static void summarise(SimulatedArm arm) {
        System.out.println("sim-arm: accepted " + arm.received().size() + " commands, rejected "
                + arm.errors() + " lines, last pose " + arm.pose());
    }

    /** The jar's version, the pom's, as every glovearm program reports it. */
    static final class Version implements picocli.CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {org.glovearm.protocol.console.Versions.of("sim-arm", SimulatedArmMain.class)};
        }
    }
}
