// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Random;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import org.glovearm.client.link.DeviceConnection;
import org.glovearm.client.link.EmulatedBoard;
import org.glovearm.client.link.LinkStats;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SerialPortOpener;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.LineFramer;

/**
 * Commands per second over the emulated 9600-bps link to the real firmware (simavr, paced to real
 * time), every reply checked.
 *
 * <p>First the line's ceiling: raw GRBL-style streaming on the port (lines sent ahead while the
 * unanswered bytes fit a 100-byte window, below the firmware's 128-byte receive buffer), with the
 * latency from the host's write of a line to its reply. Then the client's own
 * {@link SerialArmLink} (two lines in flight): flat out, a new command every 0.1 ms, far faster
 * than the line, counting the commands acknowledged per second; and at the camera's 30/s. For the
 * link the figure per call is what the capture loop pays in {@code submit} (a write on the
 * caller's thread when the window has room), and how many submits wrote their line themselves.
 * Each with the longest lines (every angle three digits, 14 bytes with LF) and with uniformly
 * random angles.
 *
 * <p>Run: {@code scripts/bench-serial.sh [commands]} (after {@code make firmware}); figures in
 * docs/benchmarks.md. Not a unit test: it takes about a minute and measures wall time.
 */
public final class SerialLinkBenchmark {
    /** Bytes allowed in flight in the raw streaming run; below the firmware's RX_BUFFER_BYTES (128). */
    private static final int STREAM_WINDOW_BYTES = 100;
    private static final long REPLY_TIMEOUT_MS = 2_000;
    private static final long FLAT_OUT_PERIOD_NS = 100_000;
    private static final long CAMERA_PERIOD_NS = 1_000_000_000L / 30;

    public static void main(String[] args) throws Exception {
        int commands = args.length > 0 ? Integer.parseInt(args[0]) : 600;
        Path dir = Files.createTempDirectory("glovearm-bench");
        // Unbounded catch-up: over a run emulated time equals wall time, so a rate per wall
        // second is a rate over the emulated line even when the shared host stalls the emulator.
        EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1.0, 1e9);
        try {
            rawStreaming(board, commands);
            System.out.println();
            linkRuns(board, commands);
        } finally {
            board.close();
            Files.deleteIfExists(dir.resolve("eeprom.bin"));
            Files.deleteIfExists(dir);
        }
    }

    private static ArmCommand command(Random random, boolean longest) {
        int lo = longest ? 100 : 0;
        return new ArmCommand(lo + random.nextInt(181 - lo), lo + random.nextInt(181 - lo), lo + random.nextInt(181 - lo));
    }

    private static String lineKind(boolean longest) {
        return longest ? "14 B" : "random";
    }

    // ---- the line's ceiling: raw streaming on the port

    private static void rawStreaming(EmulatedBoard board, int commands) throws Exception {
        DeviceConnection port = new SerialPortOpener(board.link().toString(), 9600).open();
        RawPort raw = new RawPort(port);
        raw.settle();
        System.out.printf("%-26s %-7s %8s %8s %9s %9s %9s%n", "raw port", "lines", "commands", "cmd/s",
                "lat p50", "lat p99", "lat max");
        for (boolean longest : new boolean[] {true, false}) {
            Random random = new Random(13);
            byte[][] lines = new byte[commands][];
            for (int i = 0; i < commands; i++) {
                lines[i] = ArmCommandCodec.encodeLine(command(random, longest));
            }
            long startNs = System.nanoTime();
            long[] latencyNs = raw.streaming(lines);
            double rate = commands / ((System.nanoTime() - startNs) / 1e9);
            Arrays.sort(latencyNs);
            System.out.printf("%-26s %-7s %8d %8.1f %7.1fms %7.1fms %7.1fms%n", "streaming, 100-byte window",
                    lineKind(longest), commands, rate, ms(percentile(latencyNs, 0.5)), ms(percentile(latencyNs, 0.99)),
                    ms(latencyNs[latencyNs.length - 1]));
        }
        port.close();
    }

    /** The port driven directly, GRBL's character counting without the client's link. */
    private static final class RawPort {
        private final DeviceConnection port;
        private final LinkedBlockingQueue<String> replies = new LinkedBlockingQueue<>();

        RawPort(DeviceConnection port) {
            this.port = port;
            Thread reader = new Thread(this::read, "bench-serial-reader");
            reader.setDaemon(true);
            reader.start();
        }

        /** Reads away the banner and switches off the command timeout so pauses between runs are quiet. */
        void settle() throws IOException, InterruptedException {
            send("$0=0\n".getBytes(StandardCharsets.US_ASCII));
            while (!"ok".equals(nextReply())) {
                // banner, settings message
            }
        }

        /** Sends every line, ahead while the window allows; the latency of each from write to reply. */
        long[] streaming(byte[][] lines) throws IOException, InterruptedException {
            long[] latency = new long[lines.length];
            long[] sentNs = new long[lines.length];
            ArrayDeque<Integer> inFlight = new ArrayDeque<>();
            int inFlightBytes = 0;
            int next = 0;
            for (int answered = 0; answered < lines.length; answered++) {
                while (next < lines.length && inFlightBytes + lines[next].length <= STREAM_WINDOW_BYTES) {
                    send(lines[next]);
                    sentNs[next] = System.nanoTime();
                    inFlight.add(lines[next].length);
                    inFlightBytes += lines[next].length;
                    next++;
                }
                String reply = nextReply();
                if (!"ok".equals(reply)) {
                    throw new IllegalStateException("command " + answered + " answered " + reply);
                }
                latency[answered] = System.nanoTime() - sentNs[answered];
                inFlightBytes -= inFlight.remove();
            }
            return latency;
        }

        private String nextReply() throws InterruptedException {
            String reply = replies.poll(REPLY_TIMEOUT_MS, TimeUnit.MILLISECONDS);
            if (reply == null) {
                throw new IllegalStateException("no reply within " + REPLY_TIMEOUT_MS + " ms");
            }
            return reply;
        }

        private void send(byte[] line) throws IOException {
            port.output().write(line);
            port.output().flush();
        }

        private void read() {
            LineFramer framer = new LineFramer(128);
            LineFramer.Sink sink = LineFramer.Sink.of(replies::add, dropped -> replies.add("overflow"));
            try {
                framer.feedAll(port.input(), sink);
            } catch (IOException e) {
                // the port closed at the end of the run
            }
        }
    }

    // ---- the client's SerialArmLink

    private static void linkRuns(EmulatedBoard board, int commands) throws Exception {
        System.out.printf("%-26s %-7s %8s %8s %10s %11s %11s %11s %10s%n", "SerialArmLink", "lines", "acked",
                "cmd/s", "superseded", "submit p50", "submit p99", "submit max", "by submit");
        try (SerialArmLink link = new SerialArmLink(new SerialPortOpener(board.link().toString(), 9600),
                SerialArmLink.Timing.DEFAULT)) {
            awaitConnected(link);
            for (boolean longest : new boolean[] {true, false}) {
                report("flat out (every 0.1 ms)", longest, link, drive(link, longest, FLAT_OUT_PERIOD_NS, commands, true));
                report("camera rate (30/s)", longest, link, drive(link, longest, CAMERA_PERIOD_NS, commands / 2, false));
            }
        }
    }

    /** What one run of the link did: its counters before and after, and each submit's duration. */
    private record LinkRun(LinkStats before, LinkStats after, long elapsedNs, long[] submitNs, int writtenBySubmit) {
    }

    /**
     * Submits a new command every {@code periodNs} until {@code target} commands are acknowledged
     * ({@code untilAcked}) or submitted, then waits for the link to go idle.
     */
    private static LinkRun drive(SerialArmLink link, boolean longest, long periodNs, int target, boolean untilAcked)
            throws InterruptedException {
        Random random = new Random(17);
        LinkStats before = link.stats();
        long[] submitNs = new long[1 << 16];
        int calls = 0;
        int writtenBySubmit = 0;
        long startNs = System.nanoTime();
        long nextNs = startNs;
        while ((untilAcked ? link.stats().acknowledged() - before.acknowledged() : calls) < target) {
            ArmCommand c = command(random, longest);
            long sentBefore = link.stats().sent();
            long t0 = System.nanoTime();
            link.submit(c);
            long took = System.nanoTime() - t0;
            if (link.stats().sent() > sentBefore) {
                writtenBySubmit++;
            }
            if (calls < submitNs.length) {
                submitNs[calls] = took;
            }
            calls++;
            nextNs += periodNs;
            LockSupport.parkNanos(nextNs - System.nanoTime());
        }
        awaitIdle(link);
        long elapsedNs = System.nanoTime() - startNs;
        LinkStats after = link.stats();
        if (after.rejected() != before.rejected() || after.timeouts() != before.timeouts()) {
            throw new IllegalStateException("the board refused or missed lines: " + before + " -> " + after);
        }
        return new LinkRun(before, after, elapsedNs, Arrays.copyOf(submitNs, Math.min(calls, submitNs.length)),
                writtenBySubmit);
    }

    private static void report(String mode, boolean longest, SerialArmLink link, LinkRun run) {
        long acked = run.after().acknowledged() - run.before().acknowledged();
        long superseded = run.after().superseded() - run.before().superseded();
        long[] sorted = run.submitNs().clone();
        Arrays.sort(sorted);
        System.out.printf("%-26s %-7s %8d %8.1f %10d %9.1fus %9.1fus %9.1fus %9.1f%%%n", mode, lineKind(longest),
                acked, acked / (run.elapsedNs() / 1e9), superseded, us(percentile(sorted, 0.5)),
                us(percentile(sorted, 0.99)), us(sorted[sorted.length - 1]),
                100.0 * run.writtenBySubmit() / Math.max(1, run.submitNs().length));
    }

    private static void awaitConnected(SerialArmLink link) throws InterruptedException {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!link.isConnected()) {
            if (System.nanoTime() > deadlineNs) {
                throw new IllegalStateException("the link did not connect");
            }
            Thread.sleep(5);
        }
    }

    private static void awaitIdle(SerialArmLink link) throws InterruptedException {
        long deadlineNs = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!link.isIdle()) {
            if (System.nanoTime() > deadlineNs) {
                throw new IllegalStateException("the link did not go idle: " + link.stats());
            }
            Thread.sleep(1);
        }
    }

    private static long percentile(long[] sorted, double p) {
        return sorted[Math.min(sorted.length - 1, (int) (sorted.length * p))];
    }

    private static double ms(long ns) {
        return ns / 1e6;
    }

    private static double us(long ns) {
        return ns / 1e3;
    }
}
