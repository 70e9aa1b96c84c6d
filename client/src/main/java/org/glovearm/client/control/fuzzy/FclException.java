// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

/**
 * A rule file could not be read: the message names the source, line and column, e.g.
 * {@code default.fcl:12:18: expected ';' after the term, found 'TERM'}.
 */
public final class FclException extends Exception {
    private final String source;
    private final int line;
    private final int column;

    public FclException(String source, int line, int column, String problem) {
        super(source + ":" + line + ":" + column + ": " + problem);
        this.source = source;
        this.line = line;
        this.column = column;
    }

    /** File name or resource the text came from. */
    public String source() {
        return source;
    }

    /** 1-based line of the problem; 0 when it concerns the file as a whole. */
    public int line() {
        return line;
    }

    /** 1-based column of the problem; 0 when it concerns the file or a whole line. */
    public int column() {
        return column;
    }
}
