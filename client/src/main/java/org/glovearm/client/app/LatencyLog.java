// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Locale;
import java.util.OptionalLong;

/**
 * Per frame that sent a command: {@code process_us}, frame ready to command ready (vision and
 * controller); {@code process_cpu_us}, the CPU time the capture thread used in that interval
 * (where it is much less than {@code process_us}, the thread was waiting for a core, not
 * working); {@code submit_us}, command ready to handed to every link; {@code <link>_write_us},
 * command ready to its bytes written on that link, the link's transfer excluded. Frame ready to
 * bytes written is the sum of the first and the last. A link writes on its own thread a little
 * after the frame, so each frame is settled {@code lagFrames} frames later (and all at
 * {@link #finish()}); settled frames go to the trace, if any, and into the percentiles, which
 * cover the last {@link #WINDOW} frames so a long run keeps a fixed footprint.
 */
public final class LatencyLog {
    /** Frames the percentiles cover: about 5.5 minutes at 30 fps. */
    public static final int WINDOW = 10_000;

    private record Pending(FrameResult result, FrameTiming timing) {
    }

    private final LatencyRecorder recorder;
    private final List<String> links;
    private final TraceWriter trace;
    private final int lagFrames;
    private final Deque<Pending> pending = new ArrayDeque<>();
    private final Ring processed = new Ring();
    private final Ring processedCpu = new Ring();
    private final Ring submitted = new Ring();
    private final List<Ring> total = new ArrayList<>();
    private final List<Ring> written = new ArrayList<>();
    private final long[] unwritten;

    /** {@code trace} may be null: the percentiles are still kept. */
    public LatencyLog(LatencyRecorder recorder, List<String> links, TraceWriter trace, int lagFrames) {
        this.recorder = recorder;
        this.links = List.copyOf(links);
        this.trace = trace;
        this.lagFrames = lagFrames;
        links.forEach(l -> {
            written.add(new Ring());
            total.add(new Ring());
        });
        unwritten = new long[links.size()];
    }

    /** The trace's extra columns for these links. */
    public static List<String> columns(List<String> links) {
        List<String> c = new ArrayList<>();
        c.add("process_us");
        c.add("process_cpu_us");
        c.add("submit_us");
        links.forEach(l -> c.add(l + "_write_us"));
        return c;
    }

    public void add(FrameResult r, FrameTiming t) throws IOException {
        pending.addLast(new Pending(r, t));
        while (pending.size() > lagFrames) {
            settle(pending.removeFirst());
        }
    }

    /** Settles every frame still waiting; call once the links have drained. */
    public void finish() throws IOException {
        while (!pending.isEmpty()) {
            settle(pending.removeFirst());
        }
    }

    private void settle(Pending p) throws IOException {
        List<String> extras = new ArrayList<>(links.size() + 1);
        FrameTiming t = p.timing();
        if (t.submitted()) {
            long processNs = t.commandNs() - t.readyNs();
            long submitNs = t.submittedNs() - t.commandNs();
            processed.add(processNs);
            processedCpu.add(t.processCpuNs());
            submitted.add(submitNs);
            extras.add(micros(processNs));
            extras.add(micros(t.processCpuNs()));
            extras.add(micros(submitNs));
            for (int i = 0; i < links.size(); i++) {
                OptionalLong w = recorder.latencyNs(links.get(i), p.result().command(), t.commandNs());
                if (w.isPresent()) {
                    written.get(i).add(w.getAsLong());
                    total.get(i).add(processNs + w.getAsLong());
                    extras.add(micros(w.getAsLong()));
                } else {
                    unwritten[i]++;
                    extras.add("");
                }
            }
        }
        if (trace != null) {
            trace.write(p.result(), extras);
        }
    }

    private static String micros(long ns) {
        return String.format(Locale.ROOT, "%.1f", ns / 1e3);
    }

    /** p50 and p99 lines, one for the hand-over and one per link. */
    public List<String> summary() {
        List<String> lines = new ArrayList<>();
        lines.add(line("frame ready to command ready (vision, controller)", processed, 0));
        lines.add(line("the same, CPU time of the capture thread", processedCpu, 0));
        lines.add(line("command ready to handed to every link", submitted, 0));
        for (int i = 0; i < links.size(); i++) {
            lines.add(line("command ready to bytes written on " + links.get(i), written.get(i), unwritten[i]));
            lines.add(line("frame ready to bytes written on " + links.get(i), total.get(i), 0));
        }
        return lines;
    }

    /** {p50, p99} in microseconds from command ready to bytes written on {@code link}. */
    public double[] writePercentilesUs(String link) {
        Ring r = written.get(links.indexOf(link));
        long[] s = r.samples();
        return new double[] {LatencyRecorder.percentile(s, 50) / 1e3, LatencyRecorder.percentile(s, 99) / 1e3};
    }

    /** Percentiles of the samples, or "none" when there are none (a link that never came up). */
    private static String line(String what, Ring r, long missing) {
        long[] s = r.samples();
        String unwritten = missing == 0 ? "" : " (" + missing + " commands never written: superseded or link down)";
        if (s.length == 0) {
            return what + ": none measured" + unwritten;
        }
        return String.format(Locale.ROOT, "%s: p50 %.1f us, p99 %.1f us over %d frames%s", what,
                LatencyRecorder.percentile(s, 50) / 1e3, LatencyRecorder.percentile(s, 99) / 1e3, s.length, unwritten);
    }

    /** The last {@link #WINDOW} samples. */
    private static final class Ring {
        private final long[] values = new long[WINDOW];
        private long count;

        void add(long v) {
            values[(int) (count++ % WINDOW)] = v;
        }

        long[] samples() {
            return java.util.Arrays.copyOf(values, (int) Math.min(count, WINDOW));
        }
    }
}
