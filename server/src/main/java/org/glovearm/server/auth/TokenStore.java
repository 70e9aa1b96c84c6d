// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import java.io.IOException;
import java.io.PrintStream;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.SecureRandom;
import java.util.EnumMap;
import java.util.Properties;
import java.util.Set;
import org.glovearm.protocol.net.Role;

/**
 * Keeps the role tokens in {@code tokens.properties} in the data directory. On first start the
 * file is created owner-only (rw-------) before anything is written to it, and the tokens are
 * printed once; later starts read it and refuse a file that others may read.
 */
public final class TokenStore {
    public static final String FILE_NAME = "tokens.properties";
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
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.US_ASCII)) {
            p.load(r);
        }
        EnumMap<Role, String> map = new EnumMap<>(Role.class);
        for (Role role : Role.values()) {
            map.put(role, p.getProperty(role.wireName()));
        }
        try {
            return new Tokens(map);
        } catch (IllegalArgumentException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
    }
}
