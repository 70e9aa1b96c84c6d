package org.glovearm.server.cli;

import org.glovearm.protocol.console.ConsoleLog;
import java.io.IOException;
import java.net.BindException;
import java.net.InetAddress;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.bridge.MqttConfig;
import org.glovearm.server.transport.TlsConfig;
import org.glovearm.server.web.WebConfig;
import org.glovearm.server.web.WebServer;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code java -cp ... org.glovearm.server.ServerMain --port N --data-dir D}: runs until Ctrl-C. */
@Command(name = "glovearm-server", mixinStandardHelpOptions = true, version = "glovearm server 0.1.0",
        description = "Routes glove sources to arms and observers over TCP (docs/protocol.md).")
public final class ServerMain implements Callable<Integer> {
    /** This command as picocli runs it: its mistakes are reported through its own err stream. */
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--bind", description = "Address to listen on (default ${DEFAULT-VALUE}).", defaultValue = "0.0.0.0")
    private String bind;

    @Option(names = "--port", description = "TCP port, 0 for any free one (default ${DEFAULT-VALUE}).",
            defaultValue = "" + ServerConfig.DEFAULT_PORT)
    private int port;

    @Option(names = "--data-dir", required = true, description = "Holds tokens.properties and recordings/.")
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

    @Override
    public Integer call() throws Exception {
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
        }
        stopped.await();
        return 0;
    }

    public static void main(String[] args) {
        ConsoleLog.install("server", ConsoleLog.NORMAL);
        System.exit(commandLine().execute(args));
    }

    /** The command line; a user's mistake (a port in use, a missing file) is one plain line and status 2. */
    static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new ServerMain());
        cl.setExecutionExceptionHandler((e, line, parsed) -> {
            if (e instanceof IOException || e instanceof IllegalArgumentException) {
                line.getErr().println("glovearm-server: " + plainMessage(e));
                return 2;
            }
            throw e;
        });
        return cl;
    }

    /**
     * What went wrong in words: a bind failure names the port and what usually holds it, and a
     * file the system refused is named with the reason (java.nio gives only the path).
     */
    static String plainMessage(Exception e) {
        if (e instanceof NoSuchFileException f) {
            return f.getFile() + ": no such file or folder";
        }
        if (e instanceof AccessDeniedException f) {
            return f.getFile() + ": permission denied";
        }
        if (e.getCause() instanceof BindException || e.getCause() instanceof IOException c
                && c.getCause() instanceof BindException) {
            return e.getMessage() + " (another program, e.g. a running glovearm-server service, holds the"
                    + " port: stop it or choose another port)";
        }
        return e.getMessage() == null ? e.toString() : e.getMessage();
    }
}
