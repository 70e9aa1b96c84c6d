// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import static org.glovearm.server.ServerTestSupport.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The desk's queue policy on its own: a stalled disk costs dropped, counted lines and refused
 * requests, never a blocked caller. Waits are for the desk's own thread, on the real clock.
 */
@Timeout(30)
class RecordingDeskTest {
    private static final ArmCommand CMD = new ArmCommand(10, 90, 90);

    @TempDir
    Path dir;

    private static Throwable failure(CompletableFuture<?> f) throws InterruptedException {
        try {
            f.get(20, TimeUnit.SECONDS);
            throw new AssertionError("expected a failure, got " + f.join());
        } catch (ExecutionException e) {
            return e.getCause();
        } catch (java.util.concurrent.TimeoutException e) {
            throw new AssertionError("no answer", e);
        }
    }

    /** Parks the desk's thread in a listing that waits for the stalled disk. */
    private static CompletableFuture<List<RecordingDesk.Entry>> park(RecordingDesk desk, StalledStore disk)
            throws InterruptedException {
        int before = disk.stalledCalls();
        CompletableFuture<List<RecordingDesk.Entry>> listing = desk.list();
        await(() -> disk.stalledCalls() > before, "the desk's thread waiting for the disk");
        return listing;
    }

    @Test
    void linesBeyondTheQueueAreDroppedAndCountedWithoutBlockingTheCaller() throws Exception {
        StalledStore disk = new StalledStore(dir);
        try (RecordingDesk desk = new RecordingDesk(disk, 4)) {
            assertEquals("r", desk.start("glove-1", "r").get(20, TimeUnit.SECONDS));
            CompletableFuture<List<RecordingDesk.Entry>> listing = park(desk, disk);
            for (int i = 0; i < 10; i++) {
                desk.append("glove-1", TimeUnit.MILLISECONDS.toNanos(i * 33L), CMD);
            }
            assertEquals(6, desk.droppedLines(), "four lines wait, six are dropped");
            disk.release();
            listing.get(20, TimeUnit.SECONDS);
            assertEquals(new RecordingDesk.Stopped("r", 4), desk.stop("glove-1").get(20, TimeUnit.SECONDS));
            assertEquals(List.of("# glovearm recording v=1 source=glove-1", "0 (10,90,90)", "33 (10,90,90)",
                    "66 (10,90,90)", "99 (10,90,90)"), Files.readAllLines(dir.resolve("recordings/r.rec")));
        }
    }

    @Test
    void requestsBeyondTheBoundAreRefusedAsBusy() throws Exception {
        StalledStore disk = new StalledStore(dir);
        try (RecordingDesk desk = new RecordingDesk(disk, 4)) {
            CompletableFuture<List<RecordingDesk.Entry>> listing = park(desk, disk);
            for (int i = 0; i < RecordingDesk.MAX_QUEUED_REQUESTS; i++) {
                assertFalse(desk.read("r" + i).isDone(), "queued behind the stalled disk");
            }
            Throwable busy = failure(desk.list());
            assertEquals(RecordingDesk.Refused.Reason.BUSY, assertInstanceOf(RecordingDesk.Refused.class, busy).reason());
            assertEquals(1, desk.refusedRequests());
            disk.release();
            assertEquals(List.of(), listing.get(20, TimeUnit.SECONDS));
        }
    }

    @Test
    void linesAreOnDiskOnceTheQueueRunsEmptyWithoutAStop() throws Exception {
        try (RecordingDesk desk = new RecordingDesk(new FileRecordingStore(dir), 16)) {
            desk.start("glove-1", "r").get(20, TimeUnit.SECONDS);
            desk.append("glove-1", 0, CMD);
            desk.append("glove-1", TimeUnit.MILLISECONDS.toNanos(50), CMD);
            Path file = dir.resolve("recordings/r.rec");
            await(() -> lineCount(file) == 3, "both lines flushed");
            assertTrue(desk.isRecording("glove-1"));
        }
    }

    @Test
    void aRecordingWhoseDiskFailsStopsAndOthersAreRefusedClearly() throws Exception {
        RecordingStore failing = new RecordingStore() {
            @Override
            public Recorder create(String name, String source) throws IOException {
                if (name.equals("taken")) {
                    throw new java.nio.file.FileAlreadyExistsException(name);
                }
                return new Recorder() {
                    @Override
                    public void write(Step step) throws IOException {
                        throw new IOException("disk full");
                    }

                    @Override
                    public void flush() {
                    }

                    @Override
                    public void close() {
                    }
                };
            }

            @Override
            public Recording read(String name) throws IOException {
                throw new IOException("no recording named " + name);
            }

            @Override
            public List<String> names() {
                return List.of();
            }
        };
        try (RecordingDesk desk = new RecordingDesk(failing, 16)) {
            assertInstanceOf(java.nio.file.FileAlreadyExistsException.class, failure(desk.start("glove-1", "taken")));
            assertFalse(desk.isRecording("glove-1"), "a recording that could not be created is not running");
            desk.start("glove-1", "r").get(20, TimeUnit.SECONDS);
            Throwable twice = failure(desk.start("glove-1", "again"));
            assertEquals(RecordingDesk.Refused.Reason.ALREADY_RECORDING,
                    assertInstanceOf(RecordingDesk.Refused.class, twice).reason());
            desk.append("glove-1", 0, CMD);
            await(() -> !desk.isRecording("glove-1"), "the failed recording stopped");
            Throwable stopped = failure(desk.stop("glove-1"));
            assertEquals(RecordingDesk.Refused.Reason.NOT_RECORDING,
                    assertInstanceOf(RecordingDesk.Refused.class, stopped).reason());
            assertEquals("no recording named x", failure(desk.read("x")).getMessage());
        }
    }

    @Test
    void closingGivesUpOnAStalledDiskInsteadOfHanging() throws Exception {
        StalledStore disk = new StalledStore(dir);
        RecordingDesk desk = new RecordingDesk(disk, 4);
        desk.start("glove-1", "r").get(20, TimeUnit.SECONDS);
        park(desk, disk);
        long t0 = System.nanoTime();
        desk.close(); // waits CLOSE_WAIT_MS of real time: the desk's thread is really stuck
        long tookMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
        assertTrue(tookMs < RecordingDesk.CLOSE_WAIT_MS + 5_000, "close took " + tookMs + " ms");
        assertEquals(RecordingDesk.Refused.Reason.BUSY,
                assertInstanceOf(RecordingDesk.Refused.class, failure(desk.start("glove-2", "late"))).reason());
        disk.release();
    }

    private static int lineCount(Path file) {
        try {
            return Files.readAllLines(file).size();
        } catch (IOException e) {
            return -1;
        }
    }
}
