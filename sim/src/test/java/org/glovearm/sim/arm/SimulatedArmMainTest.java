// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The README's `java -jar sim/... --port /tmp/pty-arm` before the pty exists: say how to make it. */
class SimulatedArmMainTest {
    @TempDir
    Path dir;

    @Test
    void aPortThatIsNotThereIsOnePlainLineSayingHowToMakeIt() {
        Path port = dir.resolve("pty-arm");
        StringWriter err = new StringWriter();
        CommandLine cl = SimulatedArmMain.commandLine();
        cl.setErr(new PrintWriter(err, true));
        assertEquals(2, cl.execute("--port", port.toString()));
        assertEquals("glovearm-sim-arm: " + port + " does not exist: make a pty pair first, e.g. socat"
                + " pty,raw,echo=0,link=" + port + " pty,raw,echo=0,link=/tmp/pty-client & (the client then uses"
                + " --serial /tmp/pty-client)", err.toString().strip());
    }
}
