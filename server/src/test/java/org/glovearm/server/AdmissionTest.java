// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.auth.TokenStore;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

@Timeout(30)
class AdmissionTest {
    @TempDir
    Path dir;

    @Test
    void wrongMissingOrOtherRolesTokenIsRefused() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir)) {
            String observerToken = server.tokens().of(Role.OBSERVER);
            for (String hello : new String[] {
                "hello v=1 role=source name=g token=wrong",
                "hello v=1 role=source name=g",
                "hello v=1 role=controller name=g token=" + observerToken}) {
                try (LineClient c = new LineClient(server.port())) {
                    c.send(hello);
                    String reply = c.read();
                    assertTrue(reply.startsWith("error:12 "), hello + " -> " + reply);
                    assertNull(c.read(), "refused clients are disconnected");
                }
            }
        }
    }

    @Test
    void anonymousObserversOnlyWhenConfigured() throws Exception {
        try (GloveServer server = GloveServer.start(ServerTestSupport.config(dir).allowAnonymousObservers(true).build());
             LineClient anon = new LineClient(server.port());
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            anon.send("hello v=1 role=controller name=phone");
            assertEquals("welcome v=1 name=phone role=observer idle_ms=60000", anon.read());
            anon.send("send arm-1 (1,1,1)");
            assertTrue(anon.read().startsWith("error:14 "), "an anonymous client stays read-only");
            glove.send("(5,5,5)");
            assertEquals("cmd glove-1 (5,5,5)", anon.read());
        }
    }

    @Test
    void versionGarbageAndLateHelloAreHandled() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir)) {
            try (LineClient c = new LineClient(server.port())) {
                c.send("hello v=2 role=source name=g token=" + server.tokens().of(Role.SOURCE));
                assertEquals("error:10 client speaks v=2, server speaks v=1", c.read());
                assertNull(c.read());
            }
            try (LineClient c = new LineClient(server.port())) {
                c.send("(1,2,3)");
                assertTrue(c.read().startsWith("error:11 "));
                assertNull(c.read());
            }
            try (LineClient c = new LineClient(server.port())) {
                c.sendRaw("GET / HTTP/1.1\r\nHost: x\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
                assertTrue(c.read().startsWith("error:4 "));
                assertNull(c.read());
            }
            try (LineClient c = LineClient.hello(server, Role.SOURCE, "g", null)) {
                c.send("hello v=1 role=source name=g token=" + server.tokens().of(Role.SOURCE));
                assertTrue(c.read().startsWith("error:11 "));
            }
        }
    }

    @Test
    void sameNameSameRoleReplacesTheStaleConnectionOtherRoleIsRefused() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "g1");
             LineClient first = LineClient.hello(server, Role.SOURCE, "g1", null)) {
            try (LineClient second = LineClient.hello(server, Role.SOURCE, "g1", null)) {
                assertTrue(first.read().startsWith("error:13 replaced"));
                assertNull(first.read());
                second.send("(7,7,7)");
                assertEquals("cmd g1 (7,7,7)", arm.read());
            }
            try (LineClient thief = new LineClient(server.port())) {
                thief.send("hello v=1 role=observer name=arm-1 token=" + server.tokens().of(Role.OBSERVER));
                assertTrue(thief.read().startsWith("error:13 "));
            }
        }
    }

    @Test
    void tokensAreGeneratedOnceIntoAnOwnerOnlyFileAndPrintedOnce() throws Exception {
        ByteArrayOutputStream printed = new ByteArrayOutputStream();
        Tokens first;
        try (GloveServer s = GloveServer.start(ServerConfig.builder(dir).announce(new PrintStream(printed)).build())) {
            first = s.tokens();
        }
        Path file = dir.resolve(TokenStore.FILE_NAME);
        assertEquals("rw-------", PosixFilePermissions.toString(Files.getPosixFilePermissions(file)));
        String out = printed.toString(StandardCharsets.UTF_8);
        assertTrue(out.contains(first.of(Role.CONTROLLER)), out);
        printed.reset();
        try (GloveServer s = GloveServer.start(ServerConfig.builder(dir).announce(new PrintStream(printed)).build())) {
            for (Role r : Role.values()) {
                assertEquals(first.of(r), s.tokens().of(r));
            }
        }
        assertEquals("", printed.toString(StandardCharsets.UTF_8), "tokens are printed only when generated");
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-r--r--"));
        IOException e = assertThrows(IOException.class, () -> GloveServer.start(ServerConfig.builder(dir).build()));
        assertTrue(e.getMessage().contains("chmod 600"), e.getMessage());
    }

    @Test
    void tokenCompareAcceptsOnlyTheExactToken() {
        Tokens t = Tokens.generate(new java.security.SecureRandom());
        String real = t.of(Role.ARM);
        assertTrue(t.accepts(Role.ARM, real));
        assertTrue(!t.accepts(Role.ARM, real + "x"));
        assertTrue(!t.accepts(Role.ARM, real.substring(1)));
        assertTrue(!t.accepts(Role.SOURCE, real));
        assertTrue(!t.accepts(Role.ARM, null));
    }
}
