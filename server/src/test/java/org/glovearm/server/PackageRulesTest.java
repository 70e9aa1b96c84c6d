package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The server's package rules, read from its sources: every arrow between its packages is one the
 * table allows (so no cycle can come back), the table itself has no cycle, and each outside
 * library stays in the one package that owns it. docs/architecture.md shows the same table.
 */
class PackageRulesTest {
    private static final String BASE = "org.glovearm.server";
    /** The root package's short name here. */
    private static final String ROOT = "(root)";

    /** Which server packages each package may import; a package imports its own freely. */
    static final Map<String, Set<String>> ALLOWED = Map.of(
            "cli", Set.of("web", ROOT, "transport", "bridge", "hub", "recording", "auth"),
            "web", Set.of(ROOT, "transport"),
            ROOT, Set.of("transport", "bridge", "hub", "recording", "auth"),
            "transport", Set.of("hub"),
            "bridge", Set.of("hub", "recording"),
            "hub", Set.of("recording", "auth"),
            "recording", Set.of(),
            "auth", Set.of());

    /** Outside libraries and the one package each may be used from. */
    static final Map<String, String> LIBRARY_OWNER = Map.of(
            "org.eclipse.jetty", "web",
            "io.netty", "transport",
            "picocli", "cli",
            "com.hivemq", "bridge",
            "org.HdrHistogram", "hub");

    private static final Pattern PACKAGE = Pattern.compile("^package ([\\w.]+);", Pattern.MULTILINE);
    private static final Pattern IMPORT = Pattern.compile("^import (?:static )?([\\w.]+)(?:\\.\\*)?;", Pattern.MULTILINE);
    /** A fully qualified server name used in code without an import. */
    private static final Pattern QUALIFIED = Pattern.compile("\\b" + Pattern.quote(BASE) + "\\.([a-z]\\w*)\\.[A-Z]");

    /** A source file's package and the packages and libraries it names. */
    record Source(String file, String pkg, Set<String> serverPackages, Set<String> imports) {
    }

    static Source parse(String file, String text) {
        Matcher p = PACKAGE.matcher(text);
        assertTrue(p.find(), file + " has no package line");
        String pkg = shortName(p.group(1));
        Set<String> server = new TreeSet<>();
        Set<String> imports = new TreeSet<>();
        Matcher m = IMPORT.matcher(text);
        while (m.find()) {
            imports.add(m.group(1));
            if (m.group(1).startsWith(BASE + ".")) {
                server.add(packageOf(m.group(1)));
            }
        }
        Matcher q = QUALIFIED.matcher(text.replaceAll("(?m)^(package|import) .*$", ""));
        while (q.find()) {
            server.add(q.group(1));
        }
        server.remove(pkg);
        return new Source(file, pkg, server, imports);
    }

    /** The server package of a class or member name: the first segment below the base, if lowercase. */
    private static String packageOf(String name) {
        String rest = name.substring(BASE.length() + 1);
        String first = rest.contains(".") ? rest.substring(0, rest.indexOf('.')) : rest;
        return Character.isUpperCase(first.charAt(0)) ? ROOT : first;
    }

    private static String shortName(String pkg) {
        if (pkg.equals(BASE)) {
            return ROOT;
        }
        return pkg.substring(BASE.length() + 1).split("\\.")[0];
    }

    static List<String> violations(List<Source> sources) {
        List<String> wrong = new ArrayList<>();
        for (Source s : sources) {
            Set<String> allowed = ALLOWED.get(s.pkg);
            if (allowed == null) {
                wrong.add(s.file + ": package " + s.pkg + " is not in the table");
                continue;
            }
            for (String target : s.serverPackages) {
                if (!allowed.contains(target)) {
                    wrong.add(s.file + ": " + s.pkg + " -> " + target + " is not an allowed arrow");
                }
            }
            for (String imp : s.imports) {
                if (imp.startsWith("org.glovearm.client") || imp.startsWith("org.glovearm.sim")) {
                    wrong.add(s.file + ": the server imports " + imp);
                }
                LIBRARY_OWNER.forEach((library, owner) -> {
                    if (imp.startsWith(library + ".") && !owner.equals(s.pkg)) {
                        wrong.add(s.file + ": " + imp + " belongs in " + owner);
                    }
                });
            }
        }
        return wrong;
    }

    private static List<Source> serverSources() throws IOException {
        Path root = Path.of("src/main/java/org/glovearm/server");
        assertTrue(Files.isDirectory(root), "run from the server module: " + root.toAbsolutePath());
        try (Stream<Path> files = Files.walk(root)) {
            return files.filter(f -> f.toString().endsWith(".java")).sorted().map(f -> {
                try {
                    return parse(root.relativize(f).toString(), Files.readString(f));
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }).toList();
        }
    }

    @Test
    void everyArrowBetweenServerPackagesIsAllowed() throws IOException {
        List<Source> sources = serverSources();
        assertTrue(sources.size() > 30, "found the sources: " + sources.size());
        Set<String> seen = new TreeSet<>();
        sources.forEach(s -> seen.add(s.pkg));
        assertEquals(new TreeSet<>(ALLOWED.keySet()), seen, "the table lists exactly the server's packages");
        assertEquals(List.of(), violations(sources));
    }

    @Test
    void theTableOfAllowedArrowsHasNoCycle() {
        Map<String, Integer> state = new TreeMap<>();
        for (String pkg : ALLOWED.keySet()) {
            assertEquals(List.of(), cycleFrom(pkg, state, new ArrayList<>()), "a cycle");
        }
    }

    /** Depth-first search; the path of a cycle through {@code pkg}, or an empty list. */
    private static List<String> cycleFrom(String pkg, Map<String, Integer> state, List<String> path) {
        Integer s = state.get(pkg);
        if (s != null) {
            return s == 1 ? append(path, pkg) : List.of();
        }
        state.put(pkg, 1);
        path.add(pkg);
        for (String next : ALLOWED.get(pkg)) {
            List<String> cycle = cycleFrom(next, state, path);
            if (!cycle.isEmpty()) {
                return cycle;
            }
        }
        path.remove(path.size() - 1);
        state.put(pkg, 2);
        return List.of();
    }

    private static List<String> append(List<String> path, String pkg) {
        List<String> cycle = new ArrayList<>(path);
        cycle.add(pkg);
        return cycle;
    }

    @Test
    void theRulesCatchAnArrowBackUpAQualifiedNameAndAStrayLibrary() {
        Source transportUsingRoot = parse("transport/X.java", """
                package org.glovearm.server.transport;

                import org.glovearm.server.GloveServer;
                import org.glovearm.server.hub.Hub;
                """);
        Source hubNamingWeb = parse("hub/Y.java", """
                package org.glovearm.server.hub;

                class Y { org.glovearm.server.web.WebServer web; }
                """);
        Source hubUsingJetty = parse("hub/Z.java", """
                package org.glovearm.server.hub;

                import static org.glovearm.server.recording.RecordingStore.defaultName;
                import org.eclipse.jetty.server.Server;
                """);
        assertEquals(List.of(
                "transport/X.java: transport -> (root) is not an allowed arrow",
                "hub/Y.java: hub -> web is not an allowed arrow",
                "hub/Z.java: org.eclipse.jetty.server.Server belongs in web"),
                violations(List.of(transportUsingRoot, hubNamingWeb, hubUsingJetty)));
    }
}
