// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The token can come from a file or the environment, so it need not show in {@code ps}. */
class LinkOptionsTest {
    @TempDir
    Path dir;

    private static LinkOptions parse(Map<String, String> env, String... args) {
        LinkOptions o = new LinkOptions();
        new CommandLine(o).parseArgs(args);
        o.environment = env;
        return o;
    }

    @Test
    void theTokenComesFromAFileTheEnvironmentOrTheConfigInThatOrder() throws IOException {
        Path file = dir.resolve("token");
        Files.writeString(file, "\uFEFFfrom-file-token \nsecond line ignored\n");
        ClientConfig c = parse(Map.of(LinkOptions.TOKEN_ENV, "from-env"), "--token-file", file.toString())
                .apply(ClientConfig.defaults().override("server.token", "from-config"));
        assertEquals("from-file-token", c.string("server.token"));
        assertEquals(file.toString(), c.origin("server.token"));

        c = parse(Map.of(LinkOptions.TOKEN_ENV, " from-env\n")).apply(ClientConfig.defaults().override("server.token", "cfg"));
        assertEquals("from-env", c.string("server.token"));
        assertEquals("environment GLOVEARM_TOKEN", c.origin("server.token"));

        c = parse(Map.of()).apply(ClientConfig.defaults().override("server.token", "from-config"));
        assertEquals("from-config", c.string("server.token"));
        c = parse(Map.of(LinkOptions.TOKEN_ENV, "from-env"), "--token", "given").apply(ClientConfig.defaults());
        assertEquals("given", c.string("server.token"));
    }

    @Test
    void anEmptyOrMissingTokenFileOrBothOptionsAreRefused() throws IOException {
        Path empty = Files.writeString(dir.resolve("empty"), "\n");
        IOException e = assertThrows(IOException.class,
                () -> parse(Map.of(), "--token-file", empty.toString()).apply(ClientConfig.defaults()));
        assertEquals("--token-file " + empty + ": the first line is empty", e.getMessage());
        Path binary = Files.write(dir.resolve("bin"), new byte[] {(byte) 0xFF, (byte) 0xFE, 0});
        e = assertThrows(IOException.class,
                () -> parse(Map.of(), "--token-file", binary.toString()).apply(ClientConfig.defaults()));
        assertEquals("--token-file " + binary + ": not text", e.getMessage());
        assertThrows(java.nio.file.NoSuchFileException.class,
                () -> parse(Map.of(), "--token-file", dir.resolve("none").toString()).apply(ClientConfig.defaults()));
        IllegalArgumentException both = assertThrows(IllegalArgumentException.class,
                () -> parse(Map.of(), "--token", "a", "--token-file", empty.toString()).apply(ClientConfig.defaults()));
        assertEquals("give --token or --token-file, not both", both.getMessage());
    }
}
