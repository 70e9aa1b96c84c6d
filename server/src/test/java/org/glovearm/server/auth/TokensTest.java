// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.security.SecureRandom;
import java.util.EnumMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;

class TokensTest {
    private static Map<Role, String> tokens(String prefix) {
        Map<Role, String> map = new EnumMap<>(Role.class);
        for (Role role : Role.values()) {
            map.put(role, prefix + role.wireName());
        }
        return map;
    }

    @Test
    void eachRoleAcceptsItsOwnTokenOnly() {
        Tokens tokens = new Tokens(tokens("secret-"));
        for (Role role : Role.values()) {
            assertTrue(tokens.accepts(role, "secret-" + role.wireName()), role.wireName());
            assertEquals("secret-" + role.wireName(), tokens.of(role));
            for (Role other : Role.values()) {
                if (other != role) {
                    assertFalse(tokens.accepts(role, "secret-" + other.wireName()), role + " took " + other + "'s token");
                }
            }
            assertFalse(tokens.accepts(role, null));
            assertFalse(tokens.accepts(role, ""));
            // A prefix or an extension of the token is another token.
            assertFalse(tokens.accepts(role, "secret-"));
            assertFalse(tokens.accepts(role, "secret-" + role.wireName() + "x"));
        }
    }

    @Test
    void aMissingOrMalformedTokenIsRefusedNamingTheRole() {
        Map<Role, String> missing = tokens("t-");
        missing.remove(Role.ARM);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Tokens(missing));
        assertEquals("missing or malformed token for role arm", e.getMessage());
        Map<Role, String> malformed = tokens("t-");
        malformed.put(Role.OBSERVER, "has space");
        e = assertThrows(IllegalArgumentException.class, () -> new Tokens(malformed));
        assertEquals("missing or malformed token for role observer", e.getMessage());
    }

    @Test
    void theCallersMapIsCopied() {
        Map<Role, String> map = tokens("t-");
        Tokens tokens = new Tokens(map);
        map.put(Role.ARM, "changed");
        assertTrue(tokens.accepts(Role.ARM, "t-arm"));
        assertFalse(tokens.accepts(Role.ARM, "changed"));
    }

    @Test
    void generatedTokensAre192BitsOfBase64UrlAndDifferPerRole() {
        Tokens tokens = Tokens.generate(new SecureRandom());
        Set<String> seen = new HashSet<>();
        for (Role role : Role.values()) {
            String token = tokens.of(role);
            // 24 random bytes are 32 base64 characters without padding.
            assertEquals(32, token.length(), token);
            assertTrue(NetCodec.isValidToken(token), token);
            assertTrue(seen.add(token), "two roles share " + token);
            assertTrue(tokens.accepts(role, token));
        }
        assertNotEquals(tokens.of(Role.ARM), Tokens.generate(new SecureRandom()).of(Role.ARM));
    }
}
