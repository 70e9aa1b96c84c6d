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
}
