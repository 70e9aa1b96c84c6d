// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.nio.file.Path;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** The options of {@code run}: its links, pictures and timing. Left out, each keeps the config's value. */
public final class RunOptions {
    @Mixin
    LinkOptions links;

    @Option(names = "--rules", paramLabel = "FILE", description = "Fuzzy rules in IEC 61131-7 FCL replacing the built-in default.fcl (docs/fuzzy.md). [control.rules]")
    Path rules;

    @Option(names = "--mapping", paramLabel = "MAP", description = "joint: each hand axis turns one joint, as in the paper; cartesian: the hand moves the claw in the arm's frame, raising the hand raises the claw (docs/cartesian.md). [control.mapping, default joint]")
    String mapping;

    @Option(names = "--trace", paramLabel = "FILE", description = "Write one CSV row per frame, with latencies. [trace]")
    Path trace;

    @Option(names = "--preview", negatable = true, description = "Show Fig. 2 and Fig. 3 live in a window (needs a display). [preview, default false]")
    Boolean preview;

    @Option(names = "--record-preview", paramLabel = "FILE", description = "Record Fig. 2 and Fig. 3 side by side to an MJPEG AVI, also headless. [preview.record]")
    Path recordPreview;

    @Option(names = "--figures", paramLabel = "DIR", description = "Write the paper's Fig. 2 and Fig. 3 of one frame into this folder.")
    Path figures;

    @Option(names = "--figure-frame", defaultValue = "30", description = "Frame drawn by --figures (default: ${DEFAULT-VALUE}).")
    long figureFrame;

    @Option(names = "--realtime-priority", paramLabel = "N", description = "Run the capture thread under SCHED_RR at priority N (1..99; needs root or LimitRTPRIO); 0 keeps normal priority. [realtime.priority, default 0]")
    Integer realtimePriority;

    @Option(names = "--warmup-frames", paramLabel = "N", description = "Synthetic frames run through a throwaway detector and controller before the first real one, so the first seconds are not run by the interpreter; 0 for none. [warmup.frames, default 300]")
    Integer warmupFrames;

    @Option(names = "--quiet", description = "Do not print each command (a replay then shows a progress bar on stderr).")
    boolean quiet;

    /** These options over {@code c}. */
    ClientConfig apply(ClientConfig c) throws java.io.IOException {
        return links.apply(c).override("trace", trace).override("preview", preview)
                .override("preview.record", recordPreview).override("control.rules", rules)
                .override("control.mapping", mapping)
                .override("realtime.priority", realtimePriority).override("warmup.frames", warmupFrames);
    }
}
