// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.cli;

import org.glovearm.protocol.console.ConsoleLog;
import org.glovearm.protocol.console.Versions;
import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Properties;
import java.util.logging.Level;
import java.net.BindException;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.glovearm.cli.PlainErrors;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.TokenStore;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.bridge.MqttConfig;
import org.glovearm.server.transport.TlsConfig;
import org.glovearm.server.web.WebConfig;
import org.glovearm.server.web.WebLink;
import org.glovearm.server.web.WebServer;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code glovearm-server --data-dir D [--port N] [--web-port W]}: runs until Ctrl-C or SIGTERM.
 * Settings come from the defaults, then a config file ({@code --config}, or
 * /etc/glovearm/server.properties when it exists), then the command line, as the client's do; a
 * key of the file is an option's long name ({@code web-port=8080}).
 */
@Command(name = "glovearm-server", mixinStandardHelpOptions = true, versionProvider = ServerMain.Version.class,
        description = "Routes glove sources to arms and observers over TCP (docs/protocol.md).")
public final class ServerMain implements Callable<Integer> {
    /**
     * Where the package installs the config; read when no --config is given and it exists. The
     * build's tests move it (environment GLOVEARM_SERVER_CONFIG) so an installed one is never read.
     */
    static final Path SYSTEM_CONFIG = Path.of(
            System.getenv().getOrDefault("GLOVEARM_SERVER_CONFIG", "/etc/glovearm/server.properties"));

    /** This command as picocli runs it: its mistakes are reported through its own err stream. */
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--bind", description = "Address to listen on (default ${DEFAULT-VALUE}).", defaultValue = "0.0.0.0")
    private String bind;

    @Option(names = "--port", description = "TCP port, 0 for any free one (default ${DEFAULT-VALUE}).",
            defaultValue = "" + ServerConfig.DEFAULT_PORT)
    private int port;

    @Option(names = {"-c", "--config"}, paramLabel = "FILE", description = "Settings file (Java properties, keys"
            + " below). Default: " + "/etc/glovearm/server.properties if it exists.")
    private Path config;

    @Option(names = "--data-dir", paramLabel = "DIR", description = "Holds tokens.properties and recordings/ (needed).")
    private Path dataDir;

    @Option(names = "--allow-anonymous-observers",
            description = "Admit clients without a valid token as read-only observers.")
    private boolean anonymousObservers;

    @Option(names = "--max-connections", defaultValue = "1100", description = "Connection cap (default ${DEFAULT-VALUE}).")
    private int maxConnections;

    @Option(names = "--idle-timeout-ms", defaultValue = "60000",
            description = "Disconnect clients silent this long (default ${DEFAULT-VALUE}).")
    private long idleTimeoutMs;

    @Option(names = "--tls-keystore", description = "PKCS#12 key store: serve TLS instead of plain TCP.")
    private Path tlsKeyStore;

    @Option(names = "--tls-password-file", description = "File whose first line is the key store password.")
    private Path tlsPasswordFile;

    @Option(names = "--mqtt-broker", paramLabel = "HOST:PORT",
            description = "Bridge every source stream to this MQTT broker and take arm commands from it.")
    private String mqttBroker;

    @Option(names = "--mqtt-prefix", defaultValue = "glovearm", description = "Topic prefix (default ${DEFAULT-VALUE}).")
    private String mqttPrefix;

    @Option(names = "--web-port", defaultValue = "-1", description = "Also serve the web app (page and WebSocket,"
            + " docs/protocol.md) on this port of the same address; 0 for any free one, -1 (default) for none.")
    private int webPort;

    @Option(names = {"-v", "--verbose"}, description = "Log at debug level, other libraries' info lines too.")
    private boolean verbose;

    @Option(names = {"-q", "--quiet"}, description = "Log warnings and errors only.")
    private boolean quiet;

    @Option(names = "--log-level", paramLabel = "LEVEL", description = "error, warn, info (default) or debug;"
            + " -v is debug, --quiet warn.")
    private String logLevel;

    @Option(names = "--link-host", paramLabel = "HOST", description = "The host name or address a phone reaches this"
            + " machine at, for the web app's link (default: the bound address, or this machine's LAN address).")
    private String linkHost;

    @Option(names = "--controller-link", description = "Print the web app's link with the controller token too (it"
            + " can stop arms and move them), not only the observer's.")
    private boolean controllerLink;

    @Option(names = "--print-link", description = "Print the web app's link (with --web-port, and the tokens of"
            + " --data-dir) and exit, instead of serving.")
    private boolean printLink;

    @Override
    public Integer call() throws Exception {
        ConsoleLog.level(level());
        if (dataDir == null) {
            throw new IllegalArgumentException("--data-dir DIR is needed (or data-dir=DIR in the config file): it"
                    + " holds the tokens and the recordings");
        }
        if (printLink) {
            return printLinkOnly();
        }
        boolean firstStart = !Files.exists(dataDir.resolve(TokenStore.FILE_NAME));
        ServerConfig.Builder b = ServerConfig.builder(dataDir)
                .bindAddress(InetAddress.getByName(bind))
                .port(port)
                .allowAnonymousObservers(anonymousObservers)
                .maxConnections(maxConnections)
                .idleTimeoutMs(idleTimeoutMs);
        if (tlsKeyStore != null) {
            if (tlsPasswordFile == null) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--tls-keystore needs --tls-password-file");
            }
            String password = Files.readAllLines(tlsPasswordFile).get(0).trim();
            b.tls(new TlsConfig(tlsKeyStore, password.toCharArray()));
        }
        if (mqttBroker != null) {
            int colon = mqttBroker.lastIndexOf(':');
            if (colon <= 0 || !mqttBroker.substring(colon + 1).matches("[0-9]{1,5}")) {
                throw new CommandLine.ParameterException(spec.commandLine(),
                        "--mqtt-broker wants HOST:PORT, got " + mqttBroker);
            }
            b.mqtt(new MqttConfig(mqttBroker.substring(0, colon), Integer.parseInt(mqttBroker.substring(colon + 1)),
                    mqttPrefix, "glovearm-server-" + ProcessHandle.current().pid()));
        }
        CountDownLatch stopped = new CountDownLatch(1);
        GloveServer server = GloveServer.start(b.build());
        WebServer web = webPort < 0 ? null : WebServer.start(server, WebConfig.of(InetAddress.getByName(bind), webPort));
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            server.close();
            if (web != null) {
                web.close();
            }
            stopped.countDown();
        }, "glovearm-shutdown"));
        System.out.println("glovearm server on port " + server.port() + ", data in " + dataDir);
        if (web != null) {
            System.out.println("glovearm web app on port " + web.port());
            if (firstStart || controllerLink) {
                // With the tokens, at their first showing: a phone opens it as it is.
                printLinks(web.secure() ? "https" : "http", web.port(), server.tokens());
            } else {
                System.out.println("glovearm web app link: glovearm-server --print-link (add --controller-link"
                        + " for the controls)");
            }
        }
        stopped.await();
        return 0;
    }

    private int printLinkOnly() throws IOException {
        if (webPort <= 0) {
            throw new IllegalArgumentException("--print-link needs the web app's port: --web-port PORT (or web-port="
                    + "PORT in the config file), as the server runs with");
        }
        Tokens tokens = TokenStore.loadOrCreate(dataDir, System.out);
        printLinks(tlsKeyStore != null ? "https" : "http", webPort, tokens);
        return 0;
    }

    private void printLinks(String scheme, int port, Tokens tokens) throws IOException {
        String host = linkHost != null ? linkHost : WebLink.hostFor(InetAddress.getByName(bind));
        System.out.println("glovearm web app, to watch (open it on the phone): "
                + WebLink.of(scheme, host, port, tokens.of(Role.OBSERVER), null));
        if (controllerLink) {
            System.out.println("glovearm web app, to watch and control (keep it to yourself): "
                    + WebLink.of(scheme, host, port, tokens.of(Role.OBSERVER), tokens.of(Role.CONTROLLER)));
        }
    }

    private Level level() {
        if (logLevel != null) {
            return switch (logLevel) {
                case "error" -> Level.SEVERE;
                case "warn" -> ConsoleLog.QUIET;
                case "info" -> ConsoleLog.NORMAL;
                case "debug" -> ConsoleLog.VERBOSE;
                default -> throw new IllegalArgumentException("--log-level is error, warn, info or debug, not '"
                        + logLevel + "'");
            };
        }
        return verbose ? ConsoleLog.VERBOSE : quiet ? ConsoleLog.QUIET : ConsoleLog.NORMAL;
    }

    /** The version of the jar (its manifest). */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {Versions.of("server", ServerMain.class)};
        }
    }

    public static void main(String[] args) {
        ConsoleLog.install("server", ConsoleLog.NORMAL);
        System.exit(commandLine(args).execute(args));
    }

    /** The command line; a user's mistake (a port in use, a missing file) is one plain line and status 2. */
    static CommandLine commandLine() {
        return commandLine(null);
    }

    /**
     * The command line for {@code args}: the config file they name (or the system one) gives the
     * defaults, so an option given wins over the file. A file with an unknown key or one that
     * cannot be read is refused before anything starts.
     */
    static CommandLine commandLine(String[] args) {
        CommandLine cl = new CommandLine(new ServerMain());
        List<String> keys = cl.getCommandSpec().options().stream().filter(o -> !o.usageHelp() && !o.versionHelp())
                .map(o -> o.longestName().substring(2)).filter(k -> !k.equals("config") && !k.equals("print-link"))
                .toList();
        cl.getCommandSpec().usageMessage().footer("", "Every option but --config and --print-link can be set in the"
                + " config file as KEY=VALUE, KEY its long name without the dashes: " + String.join(", ", keys) + ".",
                "An option on the command line wins over the file.");
        Path file = configFile(args);
        if (file != null) {
            Properties p = new Properties();
            try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
                p.load(r);
            } catch (IOException e) {
                return refusing(cl, "config file " + file + ": " + plainMessage(e));
            }
            for (String key : p.stringPropertyNames()) {
                if (!keys.contains(key)) {
                    return refusing(cl, "config file " + file + ": unknown key '" + key + "' (known keys: "
                            + String.join(", ", keys) + ")");
                }
                p.setProperty(key, p.getProperty(key).trim());
            }
            cl.setDefaultValueProvider(new CommandLine.PropertiesDefaultProvider(p));
        }
        cl.setExecutionExceptionHandler(PlainErrors.handler("glovearm-server", ServerMain::plainMessage,
                IOException.class, IllegalArgumentException.class));
        return cl;
    }

    /** The --config FILE of {@code args}, else the system file when it exists, else null. */
    private static Path configFile(String[] args) {
        if (args != null) {
            for (int i = 0; i < args.length; i++) {
                if ((args[i].equals("--config") || args[i].equals("-c")) && i + 1 < args.length) {
                    return Path.of(args[i + 1]);
                }
                if (args[i].startsWith("--config=")) {
                    return Path.of(args[i].substring("--config=".length()));
                }
            }
        }
        return Files.exists(SYSTEM_CONFIG) ? SYSTEM_CONFIG : null;
    }

    /** A command line that only says {@code why}, as a user's mistake: status 2. */
    private static CommandLine refusing(CommandLine cl, String why) {
        cl.setExecutionStrategy(parsed -> {
            if (parsed.isUsageHelpRequested() || parsed.isVersionHelpRequested()) {
                return new CommandLine.RunLast().execute(parsed);
            }
            cl.getErr().println("glovearm-server: " + why);
            return 2;
        });
        return cl;
    }

    /**
     * What went wrong in words: a bind failure names the port and what usually holds it, and a
     * file the system refused is named with the reason (java.nio gives only the path).
     */
    static String plainMessage(Exception e) {
        if (e.getCause() instanceof BindException || e.getCause() instanceof IOException c
                && c.getCause() instanceof BindException) {
            return e.getMessage() + " (another program, e.g. a running glovearm-server service, holds the"
                    + " port: stop it or choose another port)";
        }
        return PlainErrors.plainMessage(e);
    }
}
