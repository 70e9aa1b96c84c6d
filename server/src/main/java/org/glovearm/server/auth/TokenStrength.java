// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

/**
 * How many bits of guessing a token is worth, estimated from its length and the character classes
 * it draws from. Generated tokens are 192 bits; a hand-edited {@code source=a} is 5. The estimate
 * is generous to hex and decimal tokens (a 32-digit hex token from {@code openssl rand -hex 16}
 * counts as 128 bits) and stingy with repetition: a token of fewer than
 * {@value #MIN_DISTINCT_CHARS} distinct characters is not random whatever its length.
 */
public final class TokenStrength {
    /** The least a stored token must be worth. */
    public static final int MIN_BITS = 128;
    /** A random token of 22 or more characters has far more distinct ones than this. */
    static final int MIN_DISTINCT_CHARS = 6;

    private TokenStrength() {
    }

    /** The estimated strength of {@code token} in bits, 0 when it is too repetitive to count. */
    public static double bits(String token) {
        if (token.chars().distinct().count() < MIN_DISTINCT_CHARS) {
            return 0;
        }
        boolean digit = false;
        boolean hexLower = false;
        boolean hexUpper = false;
        boolean lower = false;
        boolean upper = false;
        boolean other = false;
        for (int i = 0; i < token.length(); i++) {
            char c = token.charAt(i);
            digit |= c >= '0' && c <= '9';
            hexLower |= c >= 'a' && c <= 'f';
            hexUpper |= c >= 'A' && c <= 'F';
            lower |= c > 'f' && c <= 'z';
            upper |= c > 'F' && c <= 'Z';
            other |= c == '_' || c == '-';
        }
        // A letter past f means the whole alphabet is in play; a-f alone is hex.
        int alphabet = (lower ? 26 : hexLower ? 6 : 0) + (upper ? 26 : hexUpper ? 6 : 0)
                + (digit ? 10 : 0) + (other ? 2 : 0);
        return token.length() * Math.log(alphabet) / Math.log(2);
    }
}
