// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import java.util.ArrayList;
import java.util.List;

/**
 * Splits FCL text into tokens with their line and column. Comments are {@code (* ... *)} and
 * {@code // ...}; anything else outside identifiers, numbers and the few symbols is an error, so a
 * binary or hostile file fails at its first odd byte instead of deep inside the parser.
 */
final class FclLexer {
    enum Kind { WORD, NUMBER, SYMBOL, END }

    record Token(Kind kind, String text, int line, int column) {
        boolean is(String word) {
            return kind != Kind.NUMBER && kind != Kind.END && text.equalsIgnoreCase(word);
        }

        String shown() {
            return kind == Kind.END ? "the end of the file" : "'" + text + "'";
        }
    }

    static final int MAX_WORD_LENGTH = 64;
    static final int MAX_NUMBER_LENGTH = 32;
    /** Longest first, so ":=" is never read as ":" and "=". */
    private static final String[] SYMBOLS = {":=", "..", ":", ";", "(", ")", ","};

    private final String source;
    private final String text;
    private int pos;
    private int line = 1;
    private int lineStart;

    private FclLexer(String source, String text) {
        this.source = source;
        this.text = text;
    }

    static List<Token> tokens(String source, String text) throws FclException {
        return new FclLexer(source, text).all();
    }

    private List<Token> all() throws FclException {
        List<Token> tokens = new ArrayList<>();
        while (true) {
            skipSpaceAndComments();
            if (pos >= text.length()) {
                tokens.add(new Token(Kind.END, "", line, column()));
                return tokens;
            }
            tokens.add(next());
        }
    }

    private int column() {
        return pos - lineStart + 1;
    }

    private void skipSpaceAndComments() throws FclException {
        while (pos < text.length()) {
            char c = text.charAt(pos);
            if (c == '\n') {
                pos++;
                line++;
                lineStart = pos;
            } else if (c == ' ' || c == '\t' || c == '\r') {
                pos++;
            } else if (text.startsWith("(*", pos)) {
                skipBlockComment();
            } else if (text.startsWith("//", pos)) {
                while (pos < text.length() && text.charAt(pos) != '\n') {
                    pos++;
                }
            } else {
                return;
            }
        }
    }

    private void skipBlockComment() throws FclException {
        int startLine = line;
        int startColumn = column();
        pos += 2;
        while (pos < text.length() && !text.startsWith("*)", pos)) {
            if (text.charAt(pos) == '\n') {
                line++;
                lineStart = pos + 1;
            }
            pos++;
        }
        if (pos >= text.length()) {
            throw new FclException(source, startLine, startColumn, "comment '(*' is never closed with '*)'");
        }
        pos += 2;
    }

    private Token next() throws FclException {
        char c = text.charAt(pos);
        int startColumn = column();
        if (Character.isLetter(c) && c < 128 || c == '_') {
            return word(startColumn);
        }
        if (isDigit(c) || (c == '-' || c == '+' || c == '.') && startsNumber(pos + 1, c)) {
            return number(startColumn);
        }
        for (String symbol : SYMBOLS) {
            if (text.startsWith(symbol, pos)) {
                pos += symbol.length();
                return new Token(Kind.SYMBOL, symbol, line, startColumn);
            }
        }
        String shown = c < 32 || c > 126 ? String.format("character U+%04X", (int) c) : "character '" + c + "'";
        throw new FclException(source, line, startColumn, "unexpected " + shown);
    }

    private boolean startsNumber(int after, char first) {
        if (after >= text.length()) {
            return false;
        }
        char next = text.charAt(after);
        // ".." is the range symbol, never the start of a number.
        return first == '.' ? isDigit(next) : isDigit(next) || next == '.' && after + 1 < text.length() && isDigit(text.charAt(after + 1));
    }

    private Token word(int startColumn) throws FclException {
        int start = pos;
        while (pos < text.length() && (Character.isLetterOrDigit(text.charAt(pos)) && text.charAt(pos) < 128 || text.charAt(pos) == '_')) {
            pos++;
        }
        if (pos - start > MAX_WORD_LENGTH) {
            throw new FclException(source, line, startColumn, "name longer than " + MAX_WORD_LENGTH + " characters");
        }
        return new Token(Kind.WORD, text.substring(start, pos), line, startColumn);
    }

    private Token number(int startColumn) throws FclException {
        int start = pos;
        if (text.charAt(pos) == '-' || text.charAt(pos) == '+') {
            pos++;
        }
        digits();
        if (pos < text.length() && text.charAt(pos) == '.' && !text.startsWith("..", pos)) {
            pos++;
            digits();
        }
        if (pos < text.length() && (text.charAt(pos) == 'e' || text.charAt(pos) == 'E')) {
            pos++;
            if (pos < text.length() && (text.charAt(pos) == '-' || text.charAt(pos) == '+')) {
                pos++;
            }
            int exponentStart = pos;
            digits();
            if (pos == exponentStart) {
                throw new FclException(source, line, startColumn, "number '" + text.substring(start, pos) + "' has no exponent digits");
            }
        }
        if (pos - start > MAX_NUMBER_LENGTH) {
            throw new FclException(source, line, startColumn, "number longer than " + MAX_NUMBER_LENGTH + " characters");
        }
        return new Token(Kind.NUMBER, text.substring(start, pos), line, startColumn);
    }

    private void digits() {
        while (pos < text.length() && isDigit(text.charAt(pos))) {
            pos++;
        }
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }
}
