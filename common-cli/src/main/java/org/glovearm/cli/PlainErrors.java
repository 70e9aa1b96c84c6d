// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.cli;

import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.util.List;
import java.util.function.Function;
import picocli.CommandLine;

/**
 * A user's mistake (a bad setting, a missing file, a port in use) ends a command with one plain
 * line, {@code PROGRAM: what went wrong}, and status 2, not a stack trace; anything else (a bug)
 * still ends with its trace. The client's and the server's command lines both install it.
 */
public final class PlainErrors {
    /** The status a user's mistake ends with (picocli's own for a bad option is 2 as well). */
    public static final int STATUS = 2;

    private PlainErrors() {
    }

    /**
     * The handler for {@code program}: exceptions of the {@code plain} kinds are printed as
     * {@code describe} words them on the command's err stream; others are rethrown.
     */
    @SafeVarargs
    @SuppressWarnings("varargs") // List.of copies the array; it is never stored or written
    public static CommandLine.IExecutionExceptionHandler handler(String program, Function<Exception, String> describe,
            Class<? extends Exception>... plain) {
        List<Class<? extends Exception>> kinds = List.of(plain);
        return (e, line, parsed) -> {
            for (Class<? extends Exception> kind : kinds) {
                if (kind.isInstance(e)) {
                    line.getErr().println(program + ": " + describe.apply(e));
                    return STATUS;
                }
            }
            throw e;
        };
    }

    /**
     * The mistake in one line. A file the system refused carries only its path as message
     * (java.nio's NoSuchFileException), which alone says nothing about what went wrong.
     */
    public static String plainMessage(Exception e) {
        if (e instanceof NoSuchFileException f) {
            return f.getFile() + ": no such file or folder";
        }
        if (e instanceof AccessDeniedException f) {
            return f.getFile() + ": permission denied";
        }
        if (e instanceof FileAlreadyExistsException f) {
            return f.getFile() + ": exists and is not a folder"; // what Files.createDirectories means by it
        }
        if (e instanceof FileSystemException f && f.getReason() == null) {
            return f.getFile() + ": cannot be used (" + e.getClass().getSimpleName() + ")";
        }
        return e.getMessage() == null ? e.toString() : e.getMessage();
    }
}
