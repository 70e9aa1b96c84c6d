// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Reads {@code tokens.properties} as the operator may have edited it: {@code key=value} (or
 * {@code key: value}) lines, {@code #} and {@code !} comments, blank lines, an optional UTF-8 byte
 * order mark. Every mistake names the file and the line, which {@link java.util.Properties} cannot
 * do (it fails on a stray byte with "Input length = 1"). Tokens are plain ASCII, so the escapes
 * and continuation lines of the full properties grammar are not needed and are refused.
 */
final class TokenFile {
    private static final byte[] BOM = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};

    private TokenFile() {
    }

    /** A value and the line it came from. */
    record Entry(String value, int line) {
    }

    /** Parses {@code bytes} read from {@code file}; keys in file order, a repeated key is refused. */
    static Map<String, Entry> parse(Path file, byte[] bytes) throws IOException {
        int start = startsWith(bytes, BOM) ? BOM.length : 0;
        Map<String, Entry> entries = new LinkedHashMap<>();
        int lineNo = 0;
        while (start < bytes.length) {
            lineNo++;
            int end = start;
            while (end < bytes.length && bytes[end] != '\n') {
                end++;
            }
            String line = decode(file, lineNo, bytes, start, end).strip();
            start = end + 1;
            if (line.isEmpty() || line.startsWith("#") || line.startsWith("!")) {
                continue;
            }
            int sep = indexOfSeparator(line);
            if (sep <= 0 || line.indexOf('\\') >= 0) {
                throw new IOException(file + ":" + lineNo + ": expected ROLE=TOKEN");
            }
            String key = line.substring(0, sep).strip();
            String value = line.substring(sep + 1).strip();
            Entry previous = entries.put(key, new Entry(value, lineNo));
            if (previous != null) {
                throw new IOException(file + ":" + lineNo + ": " + key + " is given again (first on line "
                        + previous.line() + ")");
            }
        }
        return entries;
    }

    private static int indexOfSeparator(String line) {
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if (c == '=' || c == ':') {
                return i;
            }
        }
        return -1;
    }

    private static String decode(Path file, int lineNo, byte[] bytes, int from, int to) throws IOException {
        try {
            return StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(bytes, from, to - from)).toString();
        } catch (CharacterCodingException e) {
            throw new IOException(file + ":" + lineNo + ": not UTF-8 text (is this a tokens file?)", e);
        }
    }

    private static boolean startsWith(byte[] bytes, byte[] prefix) {
        if (bytes.length < prefix.length) {
            return false;
        }
        for (int i = 0; i < prefix.length; i++) {
            if (bytes[i] != prefix[i]) {
                return false;
            }
        }
        return true;
    }
}
