// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.security.SecureRandom;
import java.util.Base64;
import java.util.EnumMap;
import java.util.Map;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.Role;

/**
 * One secret token per role. {@link #accepts} compares in constant time: both sides are hashed
 * first, so neither the content nor the length of the real token leaks through timing.
 */
public final class Tokens {
    private static final int TOKEN_BYTES = 24;
    private final Map<Role, String> byRole;

    public Tokens(Map<Role, String> byRole) {
        EnumMap<Role, String> copy = new EnumMap<>(Role.class);
        for (Role role : Role.values()) {
            String token = byRole.get(role);
            if (!NetCodec.isValidToken(token)) {
                throw new IllegalArgumentException("missing or malformed token for role " + role.wireName());
            }
            copy.put(role, token);
        }
        this.byRole = copy;
    }

    /** Fresh random tokens (192 bits each, base64url). */
    public static Tokens generate(SecureRandom random) {
        EnumMap<Role, String> map = new EnumMap<>(Role.class);
        for (Role role : Role.values()) {
            byte[] bytes = new byte[TOKEN_BYTES];
            random.nextBytes(bytes);
            map.put(role, Base64.getUrlEncoder().withoutPadding().encodeToString(bytes));
        }
        return new Tokens(map);
    }

    /** The token of a role, for the operator, the demo and tests. */
    public String of(Role role) {
        return byRole.get(role);
    }

    /** True when {@code candidate} is the token of {@code role}; {@code null} is never accepted. */
    public boolean accepts(Role role, String candidate) {
        if (candidate == null) {
            return false;
        }
        return MessageDigest.isEqual(sha256(byRole.get(role)), sha256(candidate));
    }

    private static byte[] sha256(String s) {
        try {
            return MessageDigest.getInstance("SHA-256").digest(s.getBytes(StandardCharsets.US_ASCII));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every JDK has SHA-256", e);
        }
    }
}
