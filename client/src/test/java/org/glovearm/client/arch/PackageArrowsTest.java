// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.arch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The client's package arrows (docs/architecture.md, "Inside the client"), checked on the sources
 * so they cannot regress: every package may import only what its row below allows; {@code app}
 * sits above them all. A plain reading of the import lines (and of fully qualified names in the
 * code) does the job of ArchUnit here without a library: the rule is a table of prefixes, and
 * the sources are the truth the table is held to.
 */
class PackageArrowsTest {
    private static final String CLIENT = "org.glovearm.client.";
    /** What each package may import besides the JDK's java.* (prefixes; a package may always import itself). */
    private static final Map<String, List<String>> ALLOWED = new LinkedHashMap<>();

    static {
        ALLOWED.put("base", List.of());
        ALLOWED.put("opencv", List.of("org.opencv."));
        ALLOWED.put("capture", List.of(CLIENT + "base.", CLIENT + "opencv.", "org.opencv.", "org.slf4j."));
        ALLOWED.put("vision", List.of(CLIENT + "base.", CLIENT + "opencv.", "org.opencv."));
        ALLOWED.put("control", List.of(CLIENT + "base.", CLIENT + "control.fuzzy.", "org.glovearm.protocol."));
        ALLOWED.put("control.fuzzy", List.of());
        ALLOWED.put("link", List.of(CLIENT + "base.", "org.glovearm.protocol.", "org.slf4j.", "com.fazecast."));
        ALLOWED.put("link.server", List.of(CLIENT + "base.", CLIENT + "link.", "org.glovearm.protocol.", "org.slf4j.",
                "javax.net."));
        ALLOWED.put("app", List.of(CLIENT, "org.glovearm.protocol.", "org.glovearm.cli.", "org.slf4j.", "org.opencv.",
                "picocli.", "javax.swing.", "javax.imageio."));
    }

    private static final Pattern PACKAGE = Pattern.compile("^package\\s+([\\w.]+)\\s*;", Pattern.MULTILINE);
    private static final Pattern IMPORT = Pattern.compile("^import\\s+(?:static\\s+)?([\\w.]+)(?:\\.\\*)?\\s*;",
            Pattern.MULTILINE);
    /** A fully qualified glovearm type used in code without an import, e.g. {@code org.glovearm.client.vision.X}. */
    private static final Pattern QUALIFIED = Pattern.compile("\\b(org\\.glovearm\\.[a-z][\\w.]*\\.[A-Z]\\w*)");

    @Test
    void everyClientPackageImportsOnlyWhatItsRowAllows() throws IOException {
        Map<String, List<String>> violations = new TreeMap<>();
        for (Map.Entry<Path, String> source : sources().entrySet()) {
            String pkg = packageOf(source.getValue(), source.getKey());
            String row = pkg.substring(CLIENT.length());
            assertTrue(ALLOWED.containsKey(row), "package " + pkg + " has no row in the table (and in"
                    + " docs/architecture.md): say what it may use");
            for (String dependency : dependencies(source.getValue())) {
                if (!allowed(pkg, row, dependency)) {
                    violations.computeIfAbsent(source.getKey().getFileName().toString(), k -> new ArrayList<>())
                            .add(dependency);
                }
            }
        }
        assertEquals(Map.of(), violations, "imports outside the package's row");
    }

    @Test
    void theBasePackagesAreLeavesAndNothingBelowAppReachesUp() throws IOException {
        // The arrows the redesign turned round (#18 item 4), as plain facts: no row but app's
        // names vision, control, capture, link or app, except link.server's use of link.
        Map<String, TreeSet<String>> uses = new TreeMap<>();
        for (String text : sources().values()) {
            String pkg = packageOf(text, null).substring(CLIENT.length());
            for (String d : dependencies(text)) {
                if (d.startsWith(CLIENT)) {
                    String target = d.substring(CLIENT.length(), d.lastIndexOf('.'));
                    if (!target.equals(pkg)) {
                        uses.computeIfAbsent(pkg, k -> new TreeSet<>()).add(target);
                    }
                }
            }
        }
        assertEquals(null, uses.get("base"));
        assertEquals(null, uses.get("opencv"));
        assertEquals(new TreeSet<>(List.of("base", "opencv")), uses.get("capture"));
        assertEquals(new TreeSet<>(List.of("base", "opencv")), uses.get("vision"));
        assertEquals(new TreeSet<>(List.of("base", "control.fuzzy")), uses.get("control"));
        assertEquals(new TreeSet<>(List.of("base")), uses.get("link"));
        assertEquals(new TreeSet<>(List.of("base", "link")), uses.get("link.server"));
    }

    @Test
    void theReaderSeesImportsStaticImportsAndQualifiedNames() {
        String text = "package org.glovearm.client.vision;\n"
                + "import java.util.List;\n"
                + "import static org.glovearm.client.control.Foo.bar;\n"
                + "import org.opencv.core.*;\n"
                + "class X { org.glovearm.client.app.Y y; /* org.glovearm.client.link.Z in a comment counts too */ }\n";
        assertEquals(List.of("java.util.List", "org.glovearm.client.control.Foo.bar", "org.opencv.core",
                "org.glovearm.client.app.Y", "org.glovearm.client.link.Z"), dependencies(text));
        assertTrue(!allowed("org.glovearm.client.vision", "vision", "org.glovearm.client.control.Foo.bar"));
        assertTrue(allowed("org.glovearm.client.vision", "vision", "org.opencv.core"));
        assertTrue(allowed("org.glovearm.client.vision", "vision", "java.util.List"));
        assertTrue(allowed("org.glovearm.client.vision", "vision", "org.glovearm.client.vision.Other"));
        assertTrue(!allowed("org.glovearm.client.link", "link", "org.glovearm.client.link.server.ServerLink"),
                "a sub-package is not the package itself");
    }

    private static boolean allowed(String pkg, String row, String dependency) {
        if (dependency.startsWith("java.")) {
            return true;
        }
        if (dependency.startsWith(pkg + ".") && Character.isUpperCase(dependency.charAt(pkg.length() + 1))) {
            return true; // its own package; a sub-package needs its row
        }
        return ALLOWED.get(row).stream().anyMatch(dependency::startsWith);
    }

    /** Imports (static or not, wildcards as their package) and qualified glovearm names, in order. */
    static List<String> dependencies(String text) {
        List<String> found = new ArrayList<>();
        Matcher m = IMPORT.matcher(text);
        while (m.find()) {
            found.add(m.group(1));
        }
        String body = IMPORT.matcher(PACKAGE.matcher(text).replaceAll("")).replaceAll("");
        Matcher q = QUALIFIED.matcher(body);
        while (q.find()) {
            found.add(q.group(1));
        }
        return found;
    }

    private static String packageOf(String text, Path file) {
        Matcher m = PACKAGE.matcher(text);
        assertTrue(m.find(), "no package line in " + file);
        return m.group(1);
    }

    /** Every main source of the client, by path. */
    private static Map<Path, String> sources() throws IOException {
        Path root = Path.of(System.getProperty("glovearm.repo.root", ".."), "client", "src", "main", "java");
        assertTrue(Files.isDirectory(root), "missing " + root);
        Map<Path, String> texts = new TreeMap<>();
        try (Stream<Path> files = Files.walk(root)) {
            files.filter(f -> f.toString().endsWith(".java")).forEach(f -> {
                try {
                    texts.put(f, Files.readString(f, StandardCharsets.UTF_8));
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        }
        assertTrue(texts.size() > 100, "found only " + texts.size() + " sources under " + root);
        return texts;
    }
}
