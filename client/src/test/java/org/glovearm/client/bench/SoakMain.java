// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.opencv.core.Mat;

/**
 * Replays a looping in-memory glove video through a detector and prints the process's resident
 * set (/proc/self/status VmRSS) every {@code sampleEvery} frames, one line {@code rss FRAME KB}.
 * Run by NativeMemorySoakTest in a JVM of its own whose heap is fixed and pre-touched, so that
 * any growth of the resident set is native memory (or code), never the Java heap filling up.
 * Arguments: detector, warm-up frames, soak frames, sample interval in frames.
 */
public final class SoakMain {
    private SoakMain() {
    }

    public static void main(String[] args) throws IOException {
        OpenCv.load();
        String name = args[0];
        int warmup = Integer.parseInt(args[1]);
        int soak = Integer.parseInt(args[2]);
        int sampleEvery = Integer.parseInt(args[3]);
        List<Mat> frames = SyntheticFrames.circle(640, 480, SyntheticFrames.LOOP_FRAMES);
        int ok = 0;
        try (HandDetector detector = Detectors.create(name)) {
            for (int k = 0; k < warmup + soak; k++) {
                HandDetection d = detector.detect(frames.get(k % frames.size()));
                ok += d.status() == TrackingStatus.OK ? 1 : 0;
                if (k % 100 == 0) {
                    detector.lastBinary();
                }
                if (k >= warmup && (k - warmup + 1) % sampleEvery == 0) {
                    // A released Mat's native header (about 100 bytes) is freed by its finalizer,
                    // that is after a garbage collection; the detector now allocates so little
                    // that none runs in 16,000 frames, and the headers of its submatrices would
                    // read as growth. Collecting first measures what the process keeps.
                    System.gc();
                    System.runFinalization();
                    System.out.println("rss " + (k + 1) + " " + residentKb());
                }
            }
        } finally {
            SyntheticFrames.release(frames);
        }
        System.out.println("ok " + ok + " of " + (warmup + soak));
    }

    static long residentKb() throws IOException {
        for (String line : Files.readAllLines(Path.of("/proc/self/status"))) {
            if (line.startsWith("VmRSS:")) {
                return Long.parseLong(line.replaceAll("[^0-9]", ""));
            }
        }
        throw new IOException("no VmRSS line in /proc/self/status");
    }
}
