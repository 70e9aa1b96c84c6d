// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.console;

import java.io.PrintStream;
import java.util.logging.Formatter;
import java.util.logging.Handler;
import java.util.logging.Level;
import java.util.logging.LogManager;
import java.util.logging.LogRecord;
import java.util.logging.Logger;

/**
 * The one console format of every glovearm program (client, server, simulated arm), behind
 * SLF4J's java.util.logging binding. On a terminal a line is short, as the program's own plain
 * lines are: {@code client: message} at info, {@code client: warning: message},
 * {@code client: error: message}, {@code client: debug: message}. Under systemd (JOURNAL_STREAM
 * set: stderr is the journal) it is the full form, with the level as a syslog priority prefix
 * ({@code <4>}, which journald stores as the entry's priority), the logger and the thread:
 * {@code <4>WARN org.glovearm.client.link.SerialArmLink [glovearm-serial] message}; the journal
 * adds the time.
 *
 * <p>Levels: {@link #NORMAL} is info; {@link #QUIET} (--quiet) warnings and errors only;
 * {@link #VERBOSE} (-v) debug. Other libraries' loggers (Jetty, HiveMQ, ...) stay at warnings
 * unless verbose: their info lines are their start-up chatter, not the program's news.
 *
 * <p>Lives here, in the JDK-only module every program has, so the format exists once.
 */
public final class ConsoleLog {
    public static final Level QUIET = Level.WARNING;
    public static final Level NORMAL = Level.INFO;
    public static final Level VERBOSE = Level.FINE;

    static {
        // Before the first logger is made, which fixes the manager for the JVM's life.
        if (System.getProperty("java.util.logging.manager") == null) {
            System.setProperty("java.util.logging.manager", Manager.class.getName());
        }
    }

    private static final String OURS = "org.glovearm";
    private static volatile String program = "glovearm";
    // Kept strongly: java.util.logging holds loggers weakly, so a level set on one could be lost.
    private static final Logger ROOT = Logger.getLogger("");
    private static final Logger MINE = Logger.getLogger(OURS);

    private ConsoleLog() {
    }

    /**
     * Makes the console format the only handler, for {@code programName} at {@code level}. Call
     * first in main(); again (or {@link #level}) once the options are known.
     */
    public static synchronized void install(String programName, Level level) {
        program = programName;
        for (Handler h : ROOT.getHandlers()) {
            ROOT.removeHandler(h);
        }
        ROOT.addHandler(new StderrHandler(System.getenv("JOURNAL_STREAM") != null));
        level(level);
    }

    /** Sets the level: {@link #QUIET}, {@link #NORMAL} or {@link #VERBOSE}. */
    public static synchronized void level(Level level) {
        MINE.setLevel(level);
        ROOT.setLevel(level.intValue() < NORMAL.intValue() ? level : QUIET);
        for (Handler h : ROOT.getHandlers()) {
            h.setLevel(Level.ALL);
        }
    }

    /** The level set last. */
    public static synchronized Level level() {
        return MINE.getLevel() == null ? NORMAL : MINE.getLevel();
    }

    /** --quiet: warnings and errors only, unless -v asked for more. */
    public static synchronized void quiet() {
        if (level().intValue() >= NORMAL.intValue()) {
            level(QUIET);
        }
    }

    /** The short form: program, the level unless info, the message. Pure. */
    public static String shortLine(String programName, Level level, String message) {
        String word = level.intValue() >= Level.SEVERE.intValue() ? "error: "
                : level.intValue() >= Level.WARNING.intValue() ? "warning: "
                : level.intValue() >= Level.INFO.intValue() ? "" : "debug: ";
        return programName + ": " + word + message;
    }

    /** The journal's form: syslog priority, level, logger, thread, message. Pure. */
    public static String journalLine(Level level, String logger, String thread, String message) {
        int v = level.intValue();
        String prefix = v >= Level.SEVERE.intValue() ? "<3>ERROR" : v >= Level.WARNING.intValue() ? "<4>WARN"
                : v >= Level.INFO.intValue() ? "<6>INFO" : "<7>DEBUG";
        return prefix + " " + logger + " [" + thread + "] " + message;
    }

    /**
     * Writes to whatever {@code System.err} is when a line is logged (not the one at start, as
     * the JDK's ConsoleHandler does), so a test that swaps it reads what a user would see.
     */
    private static final class StderrHandler extends Handler {
        private final boolean journal;

        StderrHandler(boolean journal) {
            this.journal = journal;
            setFormatter(new Formatter() {
                @Override
                public String format(LogRecord r) {
                    return formatMessage(r);
                }
            });
        }

        @Override
        public void publish(LogRecord r) {
            if (!isLoggable(r)) {
                return;
            }
            String message = getFormatter().format(r);
            if (r.getThrown() != null) {
                message = message + " (" + r.getThrown() + ")";
            }
            String line = journal
                    ? journalLine(r.getLevel(), r.getLoggerName(), Thread.currentThread().getName(), message)
                    : shortLine(program, r.getLevel(), message);
            PrintStream err = System.err;
            synchronized (err) {
                err.println(line);
            }
        }

        @Override
        public void flush() {
            System.err.flush();
        }

        @Override
        public void close() {
            flush();
        }
    }

    /**
     * The JDK's manager resets itself in a shutdown hook of its own, which removes the handlers
     * while the programs' hooks still log (a SIGTERM's drain, the stop, the summary's warnings):
     * those lines would be lost. This one keeps them; nothing else here resets logging.
     */
    public static final class Manager extends LogManager {
        @Override
        public void reset() {
            // kept: see the class comment
        }
    }

    /**
     * For {@code -Djava.util.logging.config.class=org.glovearm.protocol.console.ConsoleLog$Tests}:
     * the tests' JVMs log in the console format too, as the programs they exercise do.
     */
    public static final class Tests {
        public Tests() {
            install(System.getProperty("glovearm.log.program", "test"), NORMAL);
        }
    }
}
