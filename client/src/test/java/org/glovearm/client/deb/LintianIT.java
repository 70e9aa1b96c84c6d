// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * Debian's own package checker on both packages: no error and no warning; the ones left on
 * purpose are overridden in the package with the reason (src/deb/lintian-overrides, also in
 * README.Debian), so lintian shows them as overridden ("O:").
 */
class LintianIT {
    @Test
    void bothPackagesPassLintianWithOnlyTheExplainedOverrides() throws Exception {
        DebianPackage client = new DebianPackage("glovearm.deb");
        DebianPackage server = new DebianPackage("glovearm.server.deb");
        Process p = new ProcessBuilder("lintian", "--no-tag-display-limit", "--show-overrides",
                client.file.toString(), server.file.toString()).redirectErrorStream(true).start();
        String out;
        try {
            out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            assertTrue(p.waitFor(300, TimeUnit.SECONDS), "lintian finished");
        } finally {
            p.destroyForcibly();
        }
        List<String> findings = out.lines().filter(l -> l.matches("^[EW]: .*")).toList();
        assertEquals(List.of(), findings, out);
        assertTrue(out.contains("O: glovearm-client: non-standard-file-perm 0640 != 0644 [etc/glovearm/client.properties]"),
                "the override of the config's mode is read: " + out);
        assertEquals(0, p.exitValue(), out);
    }
}
