// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FileRecordingStoreTest {
    @TempDir
    Path dir;

    private static String mode(Path p) throws IOException {
        return PosixFilePermissions.toString(Files.getPosixFilePermissions(p));
    }

    @Test
    void theFolderAndEachRecordingAreCreatedOwnerOnly() throws IOException {
        FileRecordingStore store = new FileRecordingStore(dir);
        assertEquals("rwx------", mode(dir.resolve("recordings")));
        try (RecordingStore.Recorder r = store.create("wave", "glove-1")) {
            r.write(new RecordingStore.Step(0, new ArmCommand(90, 90, 90)));
        }
        assertEquals("rw-------", mode(dir.resolve("recordings/wave.rec")));
        assertEquals(1, store.read("wave").steps().size());
        assertThrows(java.nio.file.FileAlreadyExistsException.class, () -> store.create("wave", "glove-1"));
    }

    @Test
    void aFolderOthersMayWriteIsRefusedAtStartAndAtEachRead() throws IOException {
        Path recordings = Files.createDirectories(dir.resolve("recordings"));
        Files.setPosixFilePermissions(recordings, PosixFilePermissions.fromString("rwxrwxrwx"));
        IOException e = assertThrows(IOException.class, () -> GloveServer.start(ServerConfig.builder(dir).build()));
        assertEquals(recordings + " may be written by others (rwxrwxrwx), who could plant a recording to replay to"
                + " an arm; run: chmod go-w " + recordings, e.getMessage());
        Files.setPosixFilePermissions(recordings, PosixFilePermissions.fromString("rwxrwxr-x"));
        assertThrows(IOException.class, () -> new FileRecordingStore(dir), "group-writable is refused too");

        Files.setPosixFilePermissions(recordings, PosixFilePermissions.fromString("rwxr-xr-x"));
        FileRecordingStore store = new FileRecordingStore(dir);
        Files.writeString(recordings.resolve("planted.rec"), "# glovearm recording v=1 source=g\n0 (1,2,3)\n");
        assertEquals(1, store.read("planted").steps().size());
        Files.setPosixFilePermissions(recordings, PosixFilePermissions.fromString("rwx-w--w-"));
        e = assertThrows(IOException.class, () -> store.read("planted"));
        assertTrue(e.getMessage().contains("may be written by others (rwx-w--w-)"), e.getMessage());
    }

    @Test
    void aLinkInPlaceOfTheFolderIsRefused() throws IOException {
        Path elsewhere = Files.createDirectory(dir.resolve("elsewhere"));
        Path data = Files.createDirectory(dir.resolve("data"));
        Files.createSymbolicLink(data.resolve("recordings"), elsewhere);
        IOException e = assertThrows(IOException.class, () -> new FileRecordingStore(data));
        assertEquals(data.resolve("recordings") + " is not a folder (a link or a file is in its place)", e.getMessage());
    }
}
