// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.auth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Random;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TokenStoreTest {
    private static final String SOURCE = "k3J9xQ_vT2mZp8Lr4Wn6Ya1Bc5De7Fg0";
    private static final String ARM = "Qw8Er2Ty6Ui0Op4As-Df1Gh5Jk9Lz3Xc";
    private static final String OBSERVER = "0123456789abcdef0fedcba987654321"; // openssl rand -hex 16
    private static final String CONTROLLER = "Mn7Bv3Cx9Za5Sd1Fg_Hj2Kl6Po0Iu4Yt";

    @TempDir
    Path dir;

    private Path write(byte[] content) throws IOException {
        Path file = dir.resolve(TokenStore.FILE_NAME);
        Files.write(file, content);
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-------"));
        return file;
    }

    private Path write(String content) throws IOException {
        return write(content.getBytes(StandardCharsets.UTF_8));
    }

    private static String lines(String source) {
        return "# edited by hand\n\nsource=" + source + "\narm = " + ARM + "\nobserver: " + OBSERVER
                + "\r\ncontroller=" + CONTROLLER + "\n";
    }

    private IOException refusal() {
        return assertThrows(IOException.class, () -> TokenStore.loadOrCreate(dir, new PrintStream(new ByteArrayOutputStream())));
    }

    @Test
    void aHandEditedFileOfStrongTokensIsRead() throws IOException {
        write(lines(SOURCE));
        Tokens t = TokenStore.loadOrCreate(dir, System.out);
        assertEquals(SOURCE, t.of(Role.SOURCE));
        assertEquals(ARM, t.of(Role.ARM));
        assertEquals(OBSERVER, t.of(Role.OBSERVER));
        assertEquals(CONTROLLER, t.of(Role.CONTROLLER));
    }

    @Test
    void aGeneratedFileIsReadBackAndItsTokensAreStrong() throws IOException {
        Tokens first = TokenStore.loadOrCreate(dir, new PrintStream(new ByteArrayOutputStream()));
        Tokens again = TokenStore.loadOrCreate(dir, System.out);
        for (Role r : Role.values()) {
            assertEquals(first.of(r), again.of(r));
            assertTrue(TokenStrength.bits(first.of(r)) >= 190, first.of(r));
        }
    }

    @Test
    void aWeakTokenIsRefusedNamingTheFileAndLine() throws IOException {
        Path file = write(lines("a"));
        IOException e = refusal();
        assertTrue(e.getMessage().startsWith(file + ":3: the source token is too weak (about 0 bits, at least 128"),
                e.getMessage());
        // Long but repetitive, or 31 hex digits (124 bits): still weak.
        write(lines("abababababababababababababababababababab"));
        assertTrue(refusal().getMessage().startsWith(file + ":3: the source token is too weak (about 0 bits"));
        write(lines("0123456789abcdef0fedcba98765432"));
        assertTrue(refusal().getMessage().startsWith(file + ":3: the source token is too weak (about 124 bits"));
    }

    @Test
    void aMissingMalformedOrRepeatedTokenIsRefusedNamingTheLine() throws IOException {
        Path file = write("source=" + SOURCE + "\narm=" + ARM + "\nobserver=" + OBSERVER + "\n");
        assertEquals(file + ": no line controller=TOKEN; delete the file to generate new tokens", refusal().getMessage());
        write(lines("has space in it 0123456789"));
        assertEquals(file + ":3: the source token must be 1..128 characters of A-Z a-z 0-9 _ -", refusal().getMessage());
        write(lines(SOURCE) + "arm=" + ARM + "\n");
        assertEquals(file + ":7: arm is given again (first on line 4)", refusal().getMessage());
        write(lines(SOURCE) + "just words\n");
        assertEquals(file + ":7: expected ROLE=TOKEN", refusal().getMessage());
    }

    @Test
    void aUtf8ByteOrderMarkIsAccepted() throws IOException {
        byte[] text = lines(SOURCE).getBytes(StandardCharsets.UTF_8);
        byte[] withBom = new byte[text.length + 3];
        withBom[0] = (byte) 0xEF;
        withBom[1] = (byte) 0xBB;
        withBom[2] = (byte) 0xBF;
        System.arraycopy(text, 0, withBom, 3, text.length);
        write(withBom);
        assertEquals(SOURCE, TokenStore.loadOrCreate(dir, System.out).of(Role.SOURCE));
    }

    @Test
    void randomBytesAreRefusedNamingTheFileAndLine() throws IOException {
        byte[] junk = new byte[4096];
        new Random(16).nextBytes(junk);
        Path file = write(junk);
        IOException e = refusal();
        assertTrue(e.getMessage().matches("\\Q" + file + "\\E:[0-9]+: .*"), e.getMessage());
        // A stray byte in a good file names its line.
        byte[] text = lines(SOURCE).getBytes(StandardCharsets.UTF_8);
        int armLine = lines(SOURCE).indexOf("arm = ") + 7;
        text[armLine] = (byte) 0xFF;
        write(text);
        assertEquals(file + ":4: not UTF-8 text (is this a tokens file?)", refusal().getMessage());
    }

    @Test
    void aHugeFileIsRefusedUnread() throws IOException {
        Path file = write(new byte[1 << 20]);
        assertEquals(file + " is 1048576 bytes, not a tokens file (at most 65536)", refusal().getMessage());
    }

    @Test
    void strengthCountsTheAlphabetInUse() {
        assertEquals(0, TokenStrength.bits("aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"));
        assertEquals(128, TokenStrength.bits(OBSERVER), 1e-9);
        assertEquals(32 * 6, TokenStrength.bits(ARM), 1e-9);
        assertEquals(39 * Math.log(10) / Math.log(2), TokenStrength.bits("123456789012345678901234567890123456789"), 1e-9);
    }
}
