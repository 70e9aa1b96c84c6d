package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** The command-line server as a user runs it: a separate JVM, stopped with SIGTERM. */
@Timeout(value = 60, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class ServerMainTest {
    @TempDir
    Path dir;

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
