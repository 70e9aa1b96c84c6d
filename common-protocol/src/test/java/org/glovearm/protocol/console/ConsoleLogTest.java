// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.console;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.logging.Level;
import java.util.logging.Logger;
import org.junit.jupiter.api.Test;

class ConsoleLogTest {
    @Test
    void theShortFormIsProgramLevelUnlessInfoAndMessage() {
        assertEquals("client: camera is back", ConsoleLog.shortLine("client", Level.INFO, "camera is back"));
        assertEquals("client: warning: port gone", ConsoleLog.shortLine("client", Level.WARNING, "port gone"));
        assertEquals("server: error: disk full", ConsoleLog.shortLine("server", Level.SEVERE, "disk full"));
        assertEquals("client: debug: CAPTURE -> PROCESS", ConsoleLog.shortLine("client", Level.FINE, "CAPTURE -> PROCESS"));
    }

    @Test
    void theJournalFormCarriesTheSyslogPriorityLoggerAndThread() {
        assertEquals("<4>WARN org.glovearm.client.link.SerialArmLink [glovearm-serial] port gone",
                ConsoleLog.journalLine(Level.WARNING, "org.glovearm.client.link.SerialArmLink", "glovearm-serial",
                        "port gone"));
        assertEquals("<6>INFO a [main] m", ConsoleLog.journalLine(Level.INFO, "a", "main", "m"));
        assertEquals("<3>ERROR a [main] m", ConsoleLog.journalLine(Level.SEVERE, "a", "main", "m"));
        assertEquals("<7>DEBUG a [main] m", ConsoleLog.journalLine(Level.FINE, "a", "main", "m"));
    }

    @Test
    void quietKeepsWarningsOnlyAndOtherLibrariesStayAtWarnings() {
        Level before = ConsoleLog.level();
        PrintStream oldErr = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        try {
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            ConsoleLog.install("prog", ConsoleLog.NORMAL);
            Logger ours = Logger.getLogger("org.glovearm.x.Y");
            Logger theirs = Logger.getLogger("org.eclipse.jetty.Server");
            ours.info("one");
            theirs.info("jetty chatter");
            theirs.warning("jetty trouble");
            ConsoleLog.quiet();
            ours.info("two");
            ours.warning("three");
            ConsoleLog.level(ConsoleLog.VERBOSE);
            ConsoleLog.quiet(); // -v wins over --quiet
            ours.fine("four");
        } finally {
            System.setErr(oldErr);
            ConsoleLog.install(System.getProperty("glovearm.log.program", "test"), before);
        }
        assertEquals("prog: one\nprog: warning: jetty trouble\nprog: warning: three\nprog: debug: four\n",
                err.toString(StandardCharsets.UTF_8));
    }
}
