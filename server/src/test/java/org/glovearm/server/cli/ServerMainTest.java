// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.glovearm.server.LineClient;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The command-line server as a user runs it: a separate JVM, stopped with SIGTERM. */
@Timeout(value = 60, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class ServerMainTest {
    @TempDir
    Path dir;

    private record Outcome(int status, String err) {
    }

    private static Outcome run(String... args) {
        StringWriter err = new StringWriter();
        CommandLine cl = ServerMain.commandLine();
        cl.setErr(new PrintWriter(err, true));
        return new Outcome(cl.execute(args), err.toString());
    }

    @Test
    void aPortInUseIsOnePlainLineNotAStackTrace() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            int port = taken.getLocalPort();
            Outcome o = run("--bind", "127.0.0.1", "--port", Integer.toString(port), "--data-dir", dir.toString());
            assertEquals(2, o.status(), o.err());
            assertEquals("glovearm-server: cannot listen on 127.0.0.1:" + port + ": Address already in use (another"
                    + " program, e.g. a running glovearm-server service, holds the port: stop it or choose another"
                    + " port)", o.err().strip());
        }
    }

    @Test
    void aMissingFileOrABadPortIsOnePlainLine() {
        Path password = dir.resolve("password");
        Outcome noFile = run("--bind", "127.0.0.1", "--port", "0", "--data-dir", dir.toString(),
                "--tls-keystore", dir.resolve("server.p12").toString(), "--tls-password-file", password.toString());
        assertEquals(2, noFile.status(), noFile.err());
        assertEquals("glovearm-server: " + password + ": no such file or folder", noFile.err().strip());
        Outcome badPort = run("--port", "70000", "--data-dir", dir.toString());
        assertEquals(2, badPort.status(), badPort.err());
        assertEquals("glovearm-server: port 70000 outside 0..65535", badPort.err().strip());
        Outcome badBroker = run("--port", "0", "--data-dir", dir.toString(), "--mqtt-broker", "localhost:x");
        assertEquals(2, badBroker.status(), badBroker.err());
        assertTrue(badBroker.err().startsWith("--mqtt-broker wants HOST:PORT, got localhost:x"), badBroker.err());
    }

    @Test
    void runsPrintsItsTokensOnceAndStopsCleanlyOnSigterm() throws Exception {
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), ServerMain.class.getName(),
                "--bind", "127.0.0.1", "--port", "0", "--data-dir", dir.toString())
                .redirectError(ProcessBuilder.Redirect.DISCARD).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
            List<String> lines = new ArrayList<>();
            int port = -1;
            String observerToken = null;
            Pattern portLine = Pattern.compile("glovearm server on port (\\d+), data in .*");
            Pattern tokenLine = Pattern.compile("  observer = (\\S+)");
            String line;
            while (port < 0 && (line = out.readLine()) != null) {
                lines.add(line);
                Matcher m = portLine.matcher(line);
                if (m.matches()) {
                    port = Integer.parseInt(m.group(1));
                }
                Matcher t = tokenLine.matcher(line);
                if (t.matches()) {
                    observerToken = t.group(1);
                }
            }
            assertTrue(port > 0, "no port line in " + lines);
            assertNotNull(observerToken, "tokens printed on first start: " + lines);
            try (LineClient c = new LineClient(port)) {
                c.send("hello v=1 role=observer name=cli token=" + observerToken);
                assertEquals("welcome v=1 name=cli role=observer idle_ms=60000", c.read());
                p.destroy();
                assertEquals("error:19 server shutting down", c.read());
            }
            assertTrue(p.waitFor(20, TimeUnit.SECONDS), "server exits after SIGTERM");
        } finally {
            p.destroyForcibly();
        }
    }

    /** Runs {@code args} in-process with stdout captured (the links and tokens are printed there). */
    private static String stdout(String... args) {
        java.io.PrintStream old = System.out;
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        try {
            System.setOut(new java.io.PrintStream(bytes, true, StandardCharsets.UTF_8));
            StringWriter err = new StringWriter();
            CommandLine cl = ServerMain.commandLine(args);
            cl.setErr(new PrintWriter(err, true));
            int status = cl.execute(args);
            return status + "\n" + bytes.toString(StandardCharsets.UTF_8) + err;
        } finally {
            System.setOut(old);
        }
    }

    @Test
    void theConfigFileSetsOptionsTheCommandLineOverridesAndUnknownKeysAreRefused() throws Exception {
        Path config = dir.resolve("server.properties");
        java.nio.file.Files.writeString(config, "# the PC's server\ndata-dir=" + dir.resolve("data")
                + "\nweb-port=8080\nlink-host=pc.local\n");
        String link = stdout("--config", config.toString(), "--print-link");
        assertTrue(link.startsWith("0\n"), link);
        java.util.Properties tokens = new java.util.Properties();
        try (var r = java.nio.file.Files.newBufferedReader(dir.resolve("data/tokens.properties"))) {
            tokens.load(r);
        }
        assertTrue(link.contains("glovearm web app, to watch (open it on the phone): http://pc.local:8080/#observer="
                + tokens.getProperty("observer") + "\n"), link);
        assertTrue(!link.contains("controller="), "the controller token only when asked: " + link);
        String both = stdout("-c", config.toString(), "--print-link", "--controller-link", "--web-port", "9090");
        assertTrue(both.contains("http://pc.local:9090/#observer=" + tokens.getProperty("observer") + "&controller="
                + tokens.getProperty("controller") + "\n"), "the command line wins over the file: " + both);

        java.nio.file.Files.writeString(config, "data-dir=" + dir + "\nprot=7077\n");
        String typo = stdout("-c", config.toString());
        assertTrue(typo.startsWith("2\n"), typo);
        assertTrue(typo.contains("glovearm-server: config file " + config + ": unknown key 'prot' (known keys: bind,"
                + " port, data-dir,"), typo);
        String help = stdout("-c", config.toString(), "--help");
        assertTrue(help.startsWith("0\n") && help.contains("KEY its long name without the dashes: bind, port,"), help);
        String noDir = stdout("--port", "0");
        assertTrue(noDir.startsWith("2\n") && noDir.contains("--data-dir DIR is needed"), noDir);
        String badLevel = stdout("--data-dir", dir.toString(), "--log-level", "loud");
        assertTrue(badLevel.contains("--log-level is error, warn, info or debug, not 'loud'"), badLevel);
    }

    /** At the first start, with the web app on, the server prints the phone's link with the observer token. */
    @Test
    void theFirstStartPrintsTheWebAppsLink() throws Exception {
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), ServerMain.class.getName(),
                "--bind", "127.0.0.1", "--port", "0", "--web-port", "0", "--data-dir", dir.toString(), "--quiet")
                .redirectErrorStream(true).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
            List<String> lines = new ArrayList<>();
            String line;
            while ((line = out.readLine()) != null && !line.startsWith("glovearm web app, to watch")) {
                lines.add(line);
            }
            assertNotNull(line, "no link in " + lines);
            String observer = lines.stream().filter(l -> l.startsWith("  observer = ")).findFirst().orElseThrow()
                    .substring("  observer = ".length());
            assertTrue(line.matches("glovearm web app, to watch \\(open it on the phone\\): http://127\\.0\\.0\\.1:"
                    + "[0-9]+/#observer=" + observer), line);
            assertTrue(lines.stream().noneMatch(l -> l.startsWith("server: ")), "--quiet: no info lines " + lines);
        } finally {
            p.destroy();
            p.waitFor(20, TimeUnit.SECONDS);
            p.destroyForcibly();
        }
    }
}
