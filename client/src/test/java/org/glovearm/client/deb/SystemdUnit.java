// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Function;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The settings of a systemd unit file that {@link EmulatedService} needs to start and stop a
 * service as systemd would, read by the rules of systemd.syntax(7) and systemd.service(5): sections,
 * {@code #}/{@code ;} comments, backslash line continuation, repeated list settings where an empty
 * assignment resets the list, quoted words, {@code $VAR}/{@code ${VAR}} in {@code ExecStart}, time
 * spans. What this parser does not cover (specifiers such as {@code %n}, {@code ExecStart} prefixes,
 * C escapes) is refused with an {@link IllegalArgumentException}, never half-read.
 */
final class SystemdUnit {
    /** systemd's DefaultTimeoutStopSec. */
    static final Duration DEFAULT_STOP_TIMEOUT = Duration.ofSeconds(90);
    private static final Pattern SECTION = Pattern.compile("\\[([^\\]]+)\\]");
    private static final Pattern TIME_PART = Pattern.compile("(\\d+)\\s*(ms|min|sec|s|m|h)?\\s*");
    private static final Pattern VARIABLE = Pattern.compile("\\$\\{([A-Za-z_][A-Za-z0-9_]*)\\}|\\$\\$");
    private static final Pattern WHOLE_WORD_VARIABLE = Pattern.compile("\\$([A-Za-z_][A-Za-z0-9_]*)");

    /** section name, key, assignments in file order (after empty-assignment resets). */
    private final Map<String, Map<String, List<String>>> sections;

    private SystemdUnit(Map<String, Map<String, List<String>>> sections) {
        this.sections = sections;
    }

    static SystemdUnit parse(String text) {
        Map<String, Map<String, List<String>>> sections = new LinkedHashMap<>();
        Map<String, List<String>> current = null;
        String[] lines = text.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            int number = i + 1;
            StringBuilder line = new StringBuilder(lines[i].strip());
            while (line.toString().endsWith("\\") && i + 1 < lines.length) {
                line.setLength(line.length() - 1);
                line.append(' ').append(lines[++i].strip());
            }
            String l = line.toString().strip();
            if (l.isEmpty() || l.startsWith("#") || l.startsWith(";")) {
                continue;
            }
            Matcher section = SECTION.matcher(l);
            if (section.matches()) {
                current = sections.computeIfAbsent(section.group(1), k -> new LinkedHashMap<>());
                continue;
            }
            int eq = l.indexOf('=');
            if (eq <= 0 || current == null) {
                throw new IllegalArgumentException("line " + number + " is neither a section nor a setting: " + l);
            }
            List<String> values = current.computeIfAbsent(l.substring(0, eq).strip(), k -> new ArrayList<>());
            String value = l.substring(eq + 1).strip();
            if (value.isEmpty()) {
                values.clear();
            } else {
                values.add(value);
            }
        }
        return new SystemdUnit(sections);
    }

    /** Every assignment of {@code key} in {@code [Service]}, in order; empty when absent. */
    List<String> service(String key) {
        return sections.getOrDefault("Service", Map.of()).getOrDefault(key, List.of());
    }

    /** The one assignment of a single-valued {@code [Service]} setting, or {@code fallback}. */
    String serviceValue(String key, String fallback) {
        List<String> values = service(key);
        if (values.size() > 1) {
            throw new IllegalArgumentException(key + "= is set " + values.size() + " times: " + values);
        }
        return values.isEmpty() ? fallback : values.get(0);
    }

    /** The space-separated words of every assignment of a list setting (SupplementaryGroups=, ...). */
    List<String> serviceWords(String key) {
        List<String> words = new ArrayList<>();
        service(key).forEach(v -> words.addAll(words(v)));
        return words;
    }

    /** {@code Environment=} assignments, in order (a later one wins). */
    Map<String, String> environment() {
        Map<String, String> env = new LinkedHashMap<>();
        for (String word : serviceWords("Environment")) {
            putAssignment(env, word, "Environment=");
        }
        return env;
    }

    /**
     * {@code EnvironmentFile=} variables; {@code read} gives a file's text, or null when it does
     * not exist (allowed only for a file named with a leading {@code -}).
     */
    Map<String, String> environmentFiles(Function<String, String> read) {
        Map<String, String> env = new LinkedHashMap<>();
        for (String entry : service("EnvironmentFile")) {
            boolean optional = entry.startsWith("-");
            String file = optional ? entry.substring(1) : entry;
            String text = read.apply(file);
            if (text == null) {
                if (!optional) {
                    throw new IllegalArgumentException("EnvironmentFile=" + file + " does not exist");
                }
                continue;
            }
            for (String line : text.split("\n")) {
                String l = line.strip();
                if (!l.isEmpty() && !l.startsWith("#") && !l.startsWith(";")) {
                    putAssignment(env, l, file);
                }
            }
        }
        return env;
    }

    /** The one {@code ExecStart=} command (Type=simple), its variables expanded from {@code env}. */
    List<String> execStart(Map<String, String> env) {
        String line = serviceValue("ExecStart", null);
        if (line == null) {
            throw new IllegalArgumentException("no ExecStart=");
        }
        if ("-@:+!".indexOf(line.charAt(0)) >= 0) {
            throw new IllegalArgumentException("ExecStart prefix " + line.charAt(0) + " is not emulated: " + line);
        }
        if (line.contains("%")) {
            throw new IllegalArgumentException("specifiers (%) are not emulated: " + line);
        }
        List<String> argv = new ArrayList<>();
        for (String word : words(line)) {
            Matcher whole = WHOLE_WORD_VARIABLE.matcher(word);
            if (whole.matches()) {
                // "$FOO" as a word of its own: the value split at whitespace, zero or more words.
                String value = env.getOrDefault(whole.group(1), "");
                argv.addAll(value.isBlank() ? List.of() : List.of(value.strip().split("\\s+")));
            } else {
                argv.add(expandBraced(word, env));
            }
        }
        return argv;
    }

    /** {@code TimeoutStopSec=}: a number of seconds or a span such as {@code 1min 30s}. */
    Duration stopTimeout() {
        String value = serviceValue("TimeoutStopSec", null);
        return value == null ? DEFAULT_STOP_TIMEOUT : timeSpan(value);
    }

    /**
     * Exit statuses systemd counts as a clean stop: 0 and the numbers in {@code SuccessExitStatus=}.
     * Java reports a process killed by signal N as status 128 + N, the same as a process that
     * exited with 128 + N, so signal names (and systemd's default "SIGTERM is clean") cannot be
     * told apart here and are not counted: a JVM never dies of SIGTERM, it exits with 143.
     */
    Set<Integer> successExitStatuses() {
        Set<Integer> ok = new TreeSet<>(Set.of(0));
        for (String word : serviceWords("SuccessExitStatus")) {
            if (!word.startsWith("SIG")) {
                ok.add(Integer.parseInt(word));
            }
        }
        return ok;
    }

    static Duration timeSpan(String text) {
        Matcher m = TIME_PART.matcher(text.strip());
        Duration total = Duration.ZERO;
        int end = 0;
        while (m.lookingAt()) {
            long n = Long.parseLong(m.group(1));
            String unit = m.group(2) == null ? "s" : m.group(2);
            total = total.plus(switch (unit) {
                case "ms" -> Duration.ofMillis(n);
                case "s", "sec" -> Duration.ofSeconds(n);
                case "m", "min" -> Duration.ofMinutes(n);
                default -> Duration.ofHours(n);
            });
            end = m.end();
            m.region(end, m.regionEnd());
        }
        if (end == 0 || end != text.strip().length()) {
            throw new IllegalArgumentException("not a time span: " + text);
        }
        return total;
    }

    /** systemd's word splitting: whitespace-separated, "double" or 'single' quotes group, \ escapes. */
    static List<String> words(String text) {
        List<String> words = new ArrayList<>();
        StringBuilder word = null;
        char quote = 0;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (quote == 0 && Character.isWhitespace(c)) {
                if (word != null) {
                    words.add(word.toString());
                    word = null;
                }
                continue;
            }
            if (word == null) {
                word = new StringBuilder();
            }
            if (c == '\\') {
                if (++i == text.length()) {
                    throw new IllegalArgumentException("trailing backslash: " + text);
                }
                word.append(text.charAt(i));
            } else if (quote == 0 && (c == '"' || c == '\'')) {
                quote = c;
            } else if (c == quote) {
                quote = 0;
            } else {
                word.append(c);
            }
        }
        if (quote != 0) {
            throw new IllegalArgumentException("unterminated " + quote + " quote: " + text);
        }
        if (word != null) {
            words.add(word.toString());
        }
        return words;
    }

    private static String expandBraced(String word, Map<String, String> env) {
        if (VARIABLE.matcher(word).replaceAll("").contains("$")) {
            throw new IllegalArgumentException("$VAR inside a word is not emulated; systemd wants ${VAR}: " + word);
        }
        Matcher m = VARIABLE.matcher(word);
        StringBuilder out = new StringBuilder();
        while (m.find()) {
            String value = m.group(1) == null ? "$" : env.getOrDefault(m.group(1), "");
            m.appendReplacement(out, Matcher.quoteReplacement(value));
        }
        m.appendTail(out);
        return out.toString();
    }

    private static void putAssignment(Map<String, String> env, String assignment, String where) {
        int eq = assignment.indexOf('=');
        if (eq <= 0) {
            throw new IllegalArgumentException(where + ": not NAME=VALUE: " + assignment);
        }
        String value = assignment.substring(eq + 1).strip();
        if (value.startsWith("\"") || value.startsWith("'")) {
            List<String> unquoted = words(value);
            if (unquoted.size() != 1) {
                throw new IllegalArgumentException(where + ": one quoted value expected: " + assignment);
            }
            value = unquoted.get(0);
        }
        env.put(assignment.substring(0, eq).strip(), value);
    }
}
