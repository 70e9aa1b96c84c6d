// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** LICENSE is the GPL's full text and every source file names its licence in its first lines (SPDX). */
class LicenceHeaderTest {
    private static final Path ROOT = Path.of(System.getProperty("glovearm.repo.root", ".."));
    private static final String TAG = "SPDX-License-Identifier: GPL-3.0-or-later";

    private static boolean isSource(Path p) {
        String name = p.getFileName().toString();
        return name.matches(".*\\.(java|c|h|sh|js|css|html|py)") || name.equals("Makefile");
    }

    @Test
    void everySourceFileCarriesTheSpdxLine() throws IOException {
        List<Path> missing;
        try (Stream<Path> all = Files.walk(ROOT)) {
            missing = all.filter(Files::isRegularFile).filter(LicenceHeaderTest::isSource)
                    .filter(p -> !ROOT.relativize(p).toString().matches("(\\.git|.*/target|build|firmware/build)/.*"))
                    .filter(p -> {
                        try (Stream<String> lines = Files.lines(p, StandardCharsets.UTF_8)) {
                            return lines.limit(3).noneMatch(l -> l.contains(TAG));
                        } catch (IOException | java.io.UncheckedIOException e) {
                            return true;
                        }
                    }).toList();
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void theLicenceFileIsTheGplVersion3() throws IOException {
        String licence = Files.readString(ROOT.resolve("LICENSE"));
        assertTrue(licence.contains("GNU GENERAL PUBLIC LICENSE") && licence.contains("Version 3, 29 June 2007")
                && licence.contains("END OF TERMS AND CONDITIONS"), "the full text");
    }
}
