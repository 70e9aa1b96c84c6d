// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Changes the values of a few keys in a properties file's text and keeps every other byte: the
 * comments (the shipped file's hints, the user's notes), the order, blank lines, keys at their
 * defaults, line endings. {@code java.util.Properties} cannot do this (it drops comments and
 * reorders), and on a Pi the file is the package's conffile, which the user has edited.
 *
 * <p>A key already in the file gets its new value on the line that sets it (the last one, the one
 * {@code Properties} reads), with the line's own key and separator. A missing key goes after the
 * last line of its group (the part of the key before the first dot: {@code calibration.leds}
 * after the other {@code calibration.*} lines), or at the end when the group has no line yet.
 */
final class ConfigFileEdit {
    /** Heads a group written at the end of the file, so a reader knows where it came from. */
    static final String NEW_GROUP_COMMENT = "# Written by `glovearm-client calibrate --save`.";

    private ConfigFileEdit() {
    }

    /** One logical line of the file: its text (with continuation lines) and its key, or null for a comment or blank. */
    private record Line(String text, String key) {
    }

    /** {@code text} with each key of {@code updates} set to its value. Pure. */
    static String apply(String text, Map<String, String> updates) {
        String eol = text.contains("\r\n") ? "\r\n" : "\n";
        List<Line> lines = parse(text);
        Map<String, String> missing = new LinkedHashMap<>();
        updates.forEach((key, value) -> {
            int at = lastIndexOfKey(lines, key);
            if (at >= 0) {
                Line old = lines.get(at);
                lines.set(at, new Line(keyPart(old.text()) + escape(value) + lineEnd(old.text()), key));
            } else {
                missing.put(key, value);
            }
        });
        boolean endsWithNewline = lines.isEmpty() || lines.get(lines.size() - 1).text().endsWith("\n");
        for (Map.Entry<String, String> e : missing.entrySet()) {
            String group = group(e.getKey());
            String line = escape(e.getKey()) + "=" + escape(e.getValue()) + eol;
            int last = -1;
            for (int i = 0; i < lines.size(); i++) {
                if (lines.get(i).key() != null && group(lines.get(i).key()).equals(group)) {
                    last = i;
                }
            }
            if (last >= 0) {
                lines.add(last + 1, new Line(line, e.getKey()));
            } else {
                if (!endsWithNewline) {
                    // The file's last line had no newline: end it before adding after it.
                    Line tail = lines.remove(lines.size() - 1);
                    lines.add(new Line(tail.text() + eol, tail.key()));
                    endsWithNewline = true;
                }
                lines.add(new Line(NEW_GROUP_COMMENT + eol, null));
                lines.add(new Line(line, e.getKey()));
            }
        }
        StringBuilder out = new StringBuilder(text.length() + 128);
        lines.forEach(l -> out.append(l.text()));
        return out.toString();
    }

    /**
     * Rewrites {@code file} with {@code updates}, keeping the previous file as {@code FILE.bak}.
     * The new text is written into the file itself, not renamed over it, so its owner, group and
     * mode stay (the package's file is root:glovearm 640 and holds the server token).
     *
     * @return the backup's path
     */
    static Path rewrite(Path file, Map<String, String> updates) throws IOException {
        String before = Files.readString(file, StandardCharsets.UTF_8);
        Path backup = file.resolveSibling(file.getFileName() + ".bak");
        Files.copy(file, backup, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.COPY_ATTRIBUTES,
                LinkOption.NOFOLLOW_LINKS);
        Files.writeString(file, apply(before, updates), StandardCharsets.UTF_8);
        return backup;
    }

    private static int lastIndexOfKey(List<Line> lines, String key) {
        for (int i = lines.size() - 1; i >= 0; i--) {
            if (key.equals(lines.get(i).key())) {
                return i;
            }
        }
        return -1;
    }

    private static String group(String key) {
        int dot = key.indexOf('.');
        return dot < 0 ? key : key.substring(0, dot);
    }

    /** Splits the text into logical lines as {@code Properties.load} does (a line ending in an odd number of backslashes continues). */
    private static List<Line> parse(String text) {
        List<Line> lines = new ArrayList<>();
        int start = 0;
        StringBuilder logical = new StringBuilder();
        while (start < text.length()) {
            int nl = text.indexOf('\n', start);
            int end = nl < 0 ? text.length() : nl + 1;
            String physical = text.substring(start, end);
            start = end;
            boolean firstOfLogical = logical.length() == 0;
            logical.append(physical);
            String content = stripEol(physical);
            if (firstOfLogical && isCommentOrBlank(content)) {
                lines.add(new Line(logical.toString(), null)); // a comment never continues
                logical.setLength(0);
                continue;
            }
            if (endsWithOddBackslashes(content) && nl >= 0) {
                continue;
            }
            String whole = logical.toString();
            lines.add(new Line(whole, unescape(rawKey(whole))));
            logical.setLength(0);
        }
        if (logical.length() > 0) {
            String whole = logical.toString();
            lines.add(new Line(whole, unescape(rawKey(whole))));
        }
        return lines;
    }

    private static boolean isCommentOrBlank(String content) {
        String t = content.stripLeading();
        return t.isEmpty() || t.charAt(0) == '#' || t.charAt(0) == '!';
    }

    private static boolean endsWithOddBackslashes(String s) {
        int n = 0;
        for (int i = s.length() - 1; i >= 0 && s.charAt(i) == '\\'; i--) {
            n++;
        }
        return n % 2 == 1;
    }

    private static String stripEol(String s) {
        int end = s.length();
        while (end > 0 && (s.charAt(end - 1) == '\n' || s.charAt(end - 1) == '\r')) {
            end--;
        }
        return s.substring(0, end);
    }

    private static boolean isSpace(char ch) {
        return ch == ' ' || ch == '\t' || ch == '\f';
    }

    /** Index just past the key's leading whitespace. */
    private static int keyStart(String line) {
        int i = 0;
        while (i < line.length() && isSpace(line.charAt(i))) {
            i++;
        }
        return i;
    }

    /** Index of the first char of the key's terminator (unescaped '=', ':' or white space), or the line's end. */
    private static int keyEnd(String line) {
        int i = keyStart(line);
        while (i < line.length()) {
            char ch = line.charAt(i);
            if (ch == '\\') {
                i += 2;
                continue;
            }
            if (ch == '=' || ch == ':' || isSpace(ch) || ch == '\r' || ch == '\n') {
                return i;
            }
            i++;
        }
        return line.length();
    }

    private static String rawKey(String line) {
        return line.substring(keyStart(line), Math.min(keyEnd(line), line.length()));
    }

    /** The line up to where its value starts: leading space, key, separator with its spaces. */
    private static String keyPart(String line) {
        int i = keyEnd(line);
        while (i < line.length() && isSpace(line.charAt(i))) {
            i++;
        }
        if (i < line.length() && (line.charAt(i) == '=' || line.charAt(i) == ':')) {
            i++;
            while (i < line.length() && isSpace(line.charAt(i))) {
                i++;
            }
        } else if (i == keyEnd(line)) {
            // A key alone on its line ("calibration.leds"): give it a separator.
            return line.substring(0, i) + "=";
        }
        return line.substring(0, i);
    }

    /** The line's own end of line, kept as it was. */
    private static String lineEnd(String line) {
        return line.endsWith("\r\n") ? "\r\n" : line.endsWith("\n") ? "\n" : "";
    }

    private static String unescape(String raw) {
        StringBuilder b = new StringBuilder(raw.length());
        for (int i = 0; i < raw.length(); i++) {
            char ch = raw.charAt(i);
            if (ch == '\\' && i + 1 < raw.length()) {
                ch = raw.charAt(++i);
            }
            b.append(ch);
        }
        return b.toString();
    }

    /** Escapes what {@code Properties.load} would otherwise read differently. */
    static String escape(String s) {
        StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            char ch = s.charAt(i);
            switch (ch) {
                case '\\', '=', ':', '#', '!' -> b.append('\\').append(ch);
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                case ' ' -> b.append(i == 0 ? "\\ " : " ");
                default -> b.append(ch);
            }
        }
        return b.toString();
    }
}
