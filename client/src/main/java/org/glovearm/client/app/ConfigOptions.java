// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import org.glovearm.protocol.console.ConsoleLog;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import picocli.CommandLine.Option;

/** The options every sub-command has: which config file to read, and how much to log. */
public final class ConfigOptions {
    @Option(names = {"-c", "--config"}, paramLabel = "FILE",
            description = "Settings file (Java properties). Default: /etc/glovearm/client.properties if it exists.")
    Path config;

    @Option(names = {"-v", "--verbose"}, description = "Log at debug level (every state transition).")
    boolean verbose;

    /** The config file this command reads (and {@code calibrate --save} writes), or null for none. */
    Path configFile() {
        if (config != null) {
            return config;
        }
        return Files.exists(ClientConfig.SYSTEM_FILE) ? ClientConfig.SYSTEM_FILE : null;
    }

    /** Defaults, then the config file; sets the log level first, since loggers are made after parsing. */
    ClientConfig load() throws IOException {
        if (verbose) {
            ConsoleLog.level(ConsoleLog.VERBOSE);
        }
        Path file = configFile();
        return file == null ? ClientConfig.defaults() : ClientConfig.load(file);
    }
}
