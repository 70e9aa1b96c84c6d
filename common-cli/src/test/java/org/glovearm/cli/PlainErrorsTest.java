// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.util.concurrent.Callable;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Command;

class PlainErrorsTest {
    @Command(name = "t")
    static final class Failing implements Callable<Integer> {
        final Exception thrown;

        Failing(Exception thrown) {
            this.thrown = thrown;
        }

        @Override
        public Integer call() throws Exception {
            throw thrown;
        }
    }

    private static String run(Exception thrown, StringWriter err, int[] status) {
        CommandLine cl = new CommandLine(new Failing(thrown));
        cl.setErr(new PrintWriter(err, true));
        cl.setExecutionExceptionHandler(PlainErrors.handler("prog", PlainErrors::plainMessage, IOException.class,
                IllegalArgumentException.class));
        status[0] = cl.execute();
        return err.toString();
    }

    @Test
    void aMistakeIsOnePlainLineAndStatusTwo() {
        int[] status = {0};
        assertEquals("prog: serial.baud must be 9600 or 115200" + System.lineSeparator(),
                run(new IllegalArgumentException("serial.baud must be 9600 or 115200"), new StringWriter(), status));
        assertEquals(2, status[0]);
        assertEquals("prog: /x: no such file or folder" + System.lineSeparator(),
                run(new NoSuchFileException("/x"), new StringWriter(), status));
    }

    @Test
    void anythingElseIsABugAndKeepsItsTrace() {
        CommandLine cl = new CommandLine(new Failing(new IllegalStateException("bug")));
        cl.setExecutionExceptionHandler(PlainErrors.handler("prog", PlainErrors::plainMessage, IOException.class));
        StringWriter err = new StringWriter();
        cl.setErr(new PrintWriter(err, true));
        int status = cl.execute();
        assertEquals(1, status, "picocli's status for an exception the handler rethrew");
        assertTrue(err.toString().contains("java.lang.IllegalStateException: bug"), err.toString());
    }

    @Test
    void filesTheSystemRefusedAreNamedWithTheReason() {
        assertEquals("/etc/x: permission denied", PlainErrors.plainMessage(new AccessDeniedException("/etc/x")));
        assertEquals("/d: exists and is not a folder", PlainErrors.plainMessage(new FileAlreadyExistsException("/d")));
        assertEquals("/f: cannot be used (FileSystemException)", PlainErrors.plainMessage(new FileSystemException("/f")));
        assertEquals("/f: Not a directory", PlainErrors.plainMessage(new FileSystemException("/f", null, "Not a directory")));
        assertEquals("java.io.IOException", PlainErrors.plainMessage(new IOException()));
    }
}
