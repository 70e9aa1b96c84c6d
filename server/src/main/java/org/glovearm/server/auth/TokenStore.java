// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import java.io.IOException;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.SecureRandom;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import java.util.Properties;
import java.util.Set;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.Role;

/**
 * Keeps the role tokens in {@code tokens.properties} in the data directory. On first start the
 * file is created owner-only (rw-------) before anything is written to it, and the tokens are
 * printed once; later starts read it and refuse a file that others may read, or one with a token
 * under {@value TokenStrength#MIN_BITS} bits (see {@link TokenStrength}), naming the line.
 */
public final class TokenStore {
    public static final String FILE_NAME = "tokens.properties";
    /** Four tokens and comments fit in far less; a bigger file is something else put in its place. */
    private static final long MAX_FILE_BYTES = 64 * 1024;
    private static final Set<PosixFilePermission> OWNER_ONLY = PosixFilePermissions.fromString("rw-------");

    private TokenStore() {
    }

    /** Reads the tokens, or generates and stores them (printing them to {@code announce}). */
    public static Tokens loadOrCreate(Path dataDir, PrintStream announce) throws IOException {
        Files.createDirectories(dataDir);
        Path file = dataDir.resolve(FILE_NAME);
        if (Files.exists(file)) {
            return load(file);
        }
        Tokens tokens = Tokens.generate(new SecureRandom());
        try {
            Files.createFile(file, PosixFilePermissions.asFileAttribute(OWNER_ONLY));
        } catch (FileAlreadyExistsException raced) {
            return load(file);
        }
        Properties p = new Properties();
        for (Role role : Role.values()) {
            p.setProperty(role.wireName(), tokens.of(role));
        }
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.US_ASCII)) {
            p.store(w, "glovearm role tokens: keep secret; delete this file to generate new ones");
        }
        announce.println("glovearm: generated role tokens in " + file + " (shown only this once):");
        for (Role role : Role.values()) {
            announce.println("  " + role.wireName() + " = " + tokens.of(role));
        }
        return tokens;
    }

    private static Tokens load(Path file) throws IOException {
        Set<PosixFilePermission> perms = Files.getPosixFilePermissions(file);
        if (!OWNER_ONLY.containsAll(perms)) {
            throw new IOException(file + " is readable by others (" + PosixFilePermissions.toString(perms)
                    + "); run: chmod 600 " + file);
        }
        if (Files.size(file) > MAX_FILE_BYTES) {
            throw new IOException(file + " is " + Files.size(file) + " bytes, not a tokens file (at most "
                    + MAX_FILE_BYTES + ")");
        }
        Map<String, TokenFile.Entry> entries = TokenFile.parse(file, Files.readAllBytes(file));
        EnumMap<Role, String> map = new EnumMap<>(Role.class);
        for (Role role : Role.values()) {
            TokenFile.Entry e = entries.get(role.wireName());
            if (e == null) {
                throw new IOException(file + ": no line " + role.wireName() + "=TOKEN; delete the file to generate"
                        + " new tokens");
            }
            String where = file + ":" + e.line() + ": the " + role.wireName() + " token";
            if (!NetCodec.isValidToken(e.value())) {
                throw new IOException(where + " must be 1.." + NetCodec.MAX_TOKEN_CHARS
                        + " characters of A-Z a-z 0-9 _ -");
            }
            double bits = TokenStrength.bits(e.value());
            if (bits < TokenStrength.MIN_BITS) {
                throw new IOException(String.format(Locale.ROOT, "%s is too weak (about %.0f bits, at least %d"
                        + " needed): use e.g. 32 characters of base64url, or delete the file to generate new tokens",
                        where, bits, TokenStrength.MIN_BITS));
            }
            map.put(role, e.value());
        }
        return new Tokens(map);
    }
}
