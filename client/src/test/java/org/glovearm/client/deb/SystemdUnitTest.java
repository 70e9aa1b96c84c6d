// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The unit-file reader behind the package install test: what it reads, and what it refuses. */
class SystemdUnitTest {
    private static final String UNIT = """
            [Unit]
            Description=x
            # a comment
            ; another
            [Service]
            User=svc
            Environment="JAVA_OPTS=-Xmx64m -Xss512k" PLAIN=1
            Environment=MALLOC_ARENA_MAX=2
            SupplementaryGroups=video \\
              dialout
            EnvironmentFile=-/etc/default/missing
            EnvironmentFile=-/etc/default/svc
            ExecStart=/usr/bin/svc --data-dir "/var/lib/my dir" $ARGS --name=${NAME} $$HOME
            TimeoutStopSec=1min 30s
            SuccessExitStatus=143 SIGTERM
            """;
    private static final Map<String, String> FILES = Map.of("/etc/default/svc",
            "# options\nARGS=\"--bind 127.0.0.1  --port 0\"\nNAME='glove one'\n\nEMPTY=\n");

    @Test
    void readsListsQuotesContinuationsAndEnvironmentFiles() {
        SystemdUnit unit = SystemdUnit.parse(UNIT);
        assertEquals("svc", unit.serviceValue("User", "root"));
        assertEquals("root", unit.serviceValue("Group", "root"));
        assertEquals(List.of("video", "dialout"), unit.serviceWords("SupplementaryGroups"));
        assertEquals(Map.of("JAVA_OPTS", "-Xmx64m -Xss512k", "PLAIN", "1", "MALLOC_ARENA_MAX", "2"),
                unit.environment());
        Map<String, String> env = unit.environmentFiles(FILES::get);
        assertEquals(Map.of("ARGS", "--bind 127.0.0.1  --port 0", "NAME", "glove one", "EMPTY", ""), env);
        assertEquals(List.of("/usr/bin/svc", "--data-dir", "/var/lib/my dir", "--bind", "127.0.0.1", "--port", "0",
                "--name=glove one", "$HOME"), unit.execStart(env));
        assertEquals(Duration.ofSeconds(90), unit.stopTimeout());
        assertEquals(Set.of(0, 143), unit.successExitStatuses());
    }

    @Test
    void anEmptyVariableAsAWordVanishesAndAnEmptyAssignmentResetsAList() {
        SystemdUnit unit = SystemdUnit.parse("[Service]\nSupplementaryGroups=video\nSupplementaryGroups=\n"
                + "SupplementaryGroups=dialout\nExecStart=/bin/x $UNSET ${UNSET} y\n");
        assertEquals(List.of("dialout"), unit.serviceWords("SupplementaryGroups"));
        assertEquals(List.of("/bin/x", "", "y"), unit.execStart(Map.of()));
        assertEquals(SystemdUnit.DEFAULT_STOP_TIMEOUT, unit.stopTimeout());
        assertEquals(Set.of(0), unit.successExitStatuses());
    }

    @Test
    void timeSpans() {
        assertEquals(Duration.ofSeconds(10), SystemdUnit.timeSpan("10"));
        assertEquals(Duration.ofMillis(2_500), SystemdUnit.timeSpan("2s 500ms"));
        assertEquals(Duration.ofMinutes(61), SystemdUnit.timeSpan("1h1min"));
        for (String bad : List.of("", "ten", "10 parsecs", "-5", "10s junk")) {
            assertThrows(IllegalArgumentException.class, () -> SystemdUnit.timeSpan(bad), bad);
        }
    }

    @Test
    void refusesWhatItCannotReadOrDoesNotEmulate() {
        for (String bad : List.of("ExecStart=/bin/x\n", "[Service]\nnot a setting\n", "[Service]\n=value\n")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SystemdUnit.parse(bad));
            assertTrue(e.getMessage().contains("line "), e.getMessage());
        }
        for (String execStart : List.of("-/bin/x", "+/bin/x", "!/bin/x", "@/bin/x argv0", "/bin/x %n",
                "/bin/x \"unterminated", "/bin/x --a=$VAR")) {
            SystemdUnit unit = SystemdUnit.parse("[Service]\nExecStart=" + execStart + "\n");
            assertThrows(IllegalArgumentException.class, () -> unit.execStart(Map.of("VAR", "v")), execStart);
        }
        assertThrows(IllegalArgumentException.class, () -> SystemdUnit.words("trailing\\"));
        assertThrows(IllegalArgumentException.class,
                () -> SystemdUnit.parse("[Service]\nExecStart=/bin/a\nExecStart=/bin/b\n").execStart(Map.of()));
        assertThrows(IllegalArgumentException.class, () -> SystemdUnit.parse("[Service]\n").execStart(Map.of()));
        assertThrows(IllegalArgumentException.class, () -> SystemdUnit.parse("[Service]\nEnvironment=NOEQUALS\n")
                .environment());
        assertThrows(IllegalArgumentException.class, () -> SystemdUnit.parse("[Service]\nEnvironmentFile=/etc/none\n")
                .environmentFiles(f -> null));
        assertThrows(IllegalArgumentException.class, () -> SystemdUnit.parse("[Service]\nEnvironmentFile=/f\n")
                .environmentFiles(f -> "A=\"x\" \"y\"\n"));
    }
}
