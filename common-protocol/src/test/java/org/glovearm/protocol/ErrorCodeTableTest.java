// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * The promise of {@link ErrorCode}'s javadoc: the enum and the firmware's {@code codes.h} hold
 * the same table (name, number and description), so host and board read a code alike.
 */
class ErrorCodeTableTest {
    /** {@code #define ERROR_<NAME> <number> // <description>}, the form codes.h prescribes. */
    private static final Pattern DEFINE =
            Pattern.compile("^#define\\s+ERROR_([A-Z0-9_]+)\\s+(\\d+)\\s*//\\s*(.+?)\\s*$");

    @Test
    void firmwareHeaderAndEnumHoldTheSameTable() throws IOException {
        Map<String, String> header = parse(Files.readAllLines(protocolHeader(), StandardCharsets.US_ASCII));
        Map<String, String> java = new LinkedHashMap<>();
        for (ErrorCode code : ErrorCode.values()) {
            java.put(code.name(), code.code() + " " + code.description());
        }
        assertEquals(java, header, "firmware/codes.h and ErrorCode differ");
    }

    @Test
    void parserFindsOnlyWellFormedDefines() {
        Map<String, String> table = parse(List.of(
                "#define ERROR_BAD_SYNTAX 1 // line does not match the grammar",
                "#define ERROR_NO_COMMENT 9",
                "#define STATUS_OK 0",
                "  #define ERROR_INDENTED 8 // ignored: not at line start"));
        assertEquals(Map.of("BAD_SYNTAX", "1 line does not match the grammar"), table);
    }

    @Test
    void headerIsStrictAboutItsOwnForm() throws IOException {
        // A define the pattern cannot read would silently shrink the table: refuse it.
        for (String line : Files.readAllLines(protocolHeader(), StandardCharsets.US_ASCII)) {
            if (line.startsWith("#define ERROR_")) {
                assertTrue(DEFINE.matcher(line).matches(), "malformed error define: " + line);
            }
        }
    }

    private static Map<String, String> parse(Iterable<String> lines) {
        Map<String, String> table = new LinkedHashMap<>();
        for (String line : lines) {
            Matcher m = DEFINE.matcher(line);
            if (m.matches()) {
                table.put(m.group(1), Integer.parseInt(m.group(2)) + " " + m.group(3));
            }
        }
        return table;
    }

    private static Path protocolHeader() {
        String root = System.getProperty("glovearm.repo.root");
        assertNotNull(root, "system property glovearm.repo.root is not set (the root pom sets it)");
        Path header = Path.of(root, "firmware", "codes.h");
        assertTrue(Files.isRegularFile(header), "missing " + header);
        return header;
    }
}
