// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import org.glovearm.client.TestVideos;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.videoio.VideoWriter;

/**
 * A replay of a truncated or damaged copy of a committed video says how many of the frames the
 * file announces were read, and ends with a failure status; so does a file with no frame.
 */
class DamagedVideoTest {
    @TempDir
    Path dir;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    private static byte[] original() throws IOException {
        return Files.readAllBytes(TestVideos.video("steps_320x240"));
    }

    private Path third() throws IOException {
        byte[] whole = original();
        return Files.write(dir.resolve("third.avi"), Arrays.copyOf(whole, whole.length / 3));
    }

    /** 2,000 bytes flipped past the headers (seeded, so the damage is the same every run). */
    private Path flipped() throws IOException {
        byte[] b = original();
        Random r = new Random(1);
        for (int i = 0; i < 2_000; i++) {
            int at = 2_000 + r.nextInt(b.length - 2_000);
            b[at] = (byte) ~b[at];
        }
        return Files.write(dir.resolve("flipped.avi"), b);
    }

    private Path empty() throws IOException {
        Path p = dir.resolve("empty.avi");
        VideoWriter w = new VideoWriter(p.toString(), VideoWriter.fourcc('M', 'J', 'P', 'G'), 30, new Size(320, 240), true);
        assertTrue(w.isOpened());
        w.release();
        return p;
    }

    private static String readToTheEnd(Path video) throws IOException {
        Mat gray = new Mat();
        try (VideoFileSource v = new VideoFileSource(video)) {
            while (v.read(gray)) {
                assertEquals(320, gray.cols());
            }
            return "read whole";
        } finally {
            gray.release();
        }
    }

    @Test
    void aThirdOfAFileIsATruncatedRecordingNotAnEnd() throws IOException {
        Path p = third();
        IOException e = assertThrows(IOException.class, () -> readToTheEnd(p));
        assertTrue(e.getMessage().matches(".*third\\.avi ends after \\d+ of the 60 frames it announces: truncated or damaged"),
                e.getMessage());
    }

    @Test
    void flippedBytesStopTheReplayShortAndSaySo() throws IOException {
        Path p = flipped();
        IOException e = assertThrows(IOException.class, () -> readToTheEnd(p));
        assertTrue(e.getMessage().matches(".*ends after \\d+ of the 60 frames it announces.*"), e.getMessage());
    }

    @Test
    void aFileWithNoFrameIsAnError() throws IOException {
        Path p = empty();
        IOException e = assertThrows(IOException.class, () -> readToTheEnd(p));
        assertTrue(e.getMessage().contains("has no frame that can be decoded"), e.getMessage());
    }

    @Test
    void theWholeFileStillEndsAsASuccess() throws IOException {
        assertEquals("read whole", readToTheEnd(TestVideos.video("steps_320x240")));
    }

    @Test
    void aReplayThatStopsShortOrReadsNothingEndsWithAFailureStatus() throws IOException {
        for (Path p : new Path[] {third(), flipped(), empty()}) {
            ClientMainTest.Outcome o = ClientMainTest.run("run", "--video", p.toString(), "--fast", "--warmup-frames", "0",
                    "--quiet");
            assertEquals(1, o.status(), p + "\n" + o.out() + o.err());
            assertTrue(o.err().contains("client: video " + p + " failed: video " + p), o.err());
        }
        ClientMainTest.Outcome whole = ClientMainTest.run("run", "--video", TestVideos.video("steps_320x240").toString(),
                "--fast", "--warmup-frames", "0", "--quiet");
        assertEquals(0, whole.status(), whole.err());
    }
}
