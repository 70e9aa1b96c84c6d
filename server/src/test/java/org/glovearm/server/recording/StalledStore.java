// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A disk that stalls: files as {@link FileRecordingStore} keeps them, but every write, read and
 * listing waits until {@link #release} (at most a minute, so a forgotten release cannot hang a
 * build). Creating a recording does not stall, so a recording can start before the disk hangs.
 */
public final class StalledStore implements RecordingStore {
    private final FileRecordingStore files;
    private final CountDownLatch released = new CountDownLatch(1);
    private final AtomicInteger stalled = new AtomicInteger();

    public StalledStore(Path dataDir) throws IOException {
        this.files = new FileRecordingStore(dataDir);
    }

    /** Lets the disk answer, for good. */
    public void release() {
        released.countDown();
    }

    /** Calls that have waited for the disk so far, finished or not. */
    public int stalledCalls() {
        return stalled.get();
    }

    @Override
    public Recorder create(String name, String source) throws IOException {
        Recorder r = files.create(name, source);
        return new Recorder() {
            @Override
            public void write(Step step) throws IOException {
                stall();
                r.write(step);
            }

            @Override
            public void flush() throws IOException {
                stall();
                r.flush();
            }

            @Override
            public void close() throws IOException {
                r.close();
            }
        };
    }

    @Override
    public Recording read(String name) throws IOException {
        stall();
        return files.read(name);
    }

    @Override
    public List<String> names() throws IOException {
        stall();
        return files.names();
    }

    private void stall() throws IOException {
        stalled.incrementAndGet();
        try {
            if (!released.await(1, TimeUnit.MINUTES)) {
                throw new IOException("the test never released the stalled disk");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while stalled", e);
        }
    }
}
