// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.bench.SoakMain;
import org.junit.jupiter.api.Test;

/**
 * No per-frame growth of native memory: {@link SoakMain} replays 6,000 frames through the default
 * detector (after a 10,000-frame warm-up that lets the JIT finish compiling; its Fig. 2 image
 * drawn every 100th frame) in a JVM of its own with a fixed, pre-touched 96 MB heap, reading
 * VmRSS every 500 frames, each time after a garbage collection and finalization (OpenCV's Java
 * bindings free a released Mat's native header only in its finalizer). The resident set may grow
 * by at most {@link #BOUND_KB} between the first and the last reading: one leaked 640x480 Mat a
 * frame would add 1.8 GB. Measured here: +0.3 MB (without the collection, +4.4 MB, all of it
 * headers waiting for a collection that never came).
 */
class NativeMemorySoakTest {
    static final long BOUND_KB = 4 * 1024;
    private static final long TIMEOUT_S = 120;

    @Test
    void residentMemoryStaysFlatOverSixThousandFrames() throws IOException, InterruptedException {
        assumeTrue(Files.isReadable(Path.of("/proc/self/status")), "needs Linux /proc");
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        ProcessBuilder pb = new ProcessBuilder(java.toString(), "-Xms96m", "-Xmx96m", "-XX:+AlwaysPreTouch",
                "-Djava.library.path=" + System.getProperty("java.library.path"), "-cp",
                System.getProperty("java.class.path"), SoakMain.class.getName(), Detectors.DEFAULT, "10000", "6000",
                "500");
        pb.redirectErrorStream(true);
        Process p = pb.start();
        List<String> output = Collections.synchronizedList(new ArrayList<>());
        // Read on a thread of its own so that a hung child is killed at the timeout rather than
        // holding the build on a read that never ends.
        Thread reader = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    output.add(line);
                }
            } catch (IOException ended) {
                // the child was killed; its output so far is reported below
            }
        }, "soak-output");
        reader.start();
        boolean finished = p.waitFor(TIMEOUT_S, TimeUnit.SECONDS);
        if (!finished) {
            p.destroyForcibly().waitFor();
        }
        reader.join();
        assertTrue(finished, "the soak did not end within " + TIMEOUT_S + " s: " + output);
        assertEquals(0, p.exitValue(), String.join("\n", output));
        List<Long> samplesKb = output.stream().filter(line -> line.startsWith("rss "))
                .map(line -> Long.parseLong(line.split(" ")[2])).toList();
        assertTrue(output.contains("ok 16000 of 16000"), "every frame shows the whole hand: " + output);
        assertEquals(12, samplesKb.size(), String.join("\n", output));
        long growthKb = samplesKb.get(samplesKb.size() - 1) - samplesKb.get(0);
        System.out.printf("soak: VmRSS every 500 frames %s kB: %+d kB over 6000 frames (bound %d kB)%n", samplesKb,
                growthKb, BOUND_KB);
        assertTrue(growthKb <= BOUND_KB, "VmRSS grew by " + growthKb + " kB: " + samplesKb);
    }
}
