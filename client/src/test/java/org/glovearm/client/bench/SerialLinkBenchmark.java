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
import org.glovearm.client.link.DeviceConnection;
import org.glovearm.client.link.EmulatedBoard;
import org.glovearm.client.link.SerialPortOpener;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.LineFramer;

/**
 * Commands per second over the emulated 9600-bps link to the real firmware (simavr, paced to real
 * time), every reply checked, and the latency from the last byte written to the reply.
 *
 * <p>Two ways of sending: stop-and-wait (one command in flight, what {@code SerialArmLink} does)
 * and streaming (GRBL's character counting: lines are sent ahead while the bytes not yet answered
 * fit the firmware's 128-byte receive buffer; replies come back in order). Each with the longest
 * lines (every angle three digits, 14 bytes with LF) and with uniformly random angles.
 *
 * <p>Run: {@code scripts/bench-serial.sh [commands]} (after {@code make firmware}); figures in
 * docs/benchmarks.md. Not a unit test: it takes about a minute and measures wall time.
 */
public final class SerialLinkBenchmark {
    /** Bytes allowed in flight when streaming; below the firmware's RX_BUFFER_BYTES (128). */
    private static final int STREAM_WINDOW_BYTES = 100;
    private static final long REPLY_TIMEOUT_MS = 2_000;

    private final DeviceConnection port;
    private final LinkedBlockingQueue<String> replies = new LinkedBlockingQueue<>();

    private SerialLinkBenchmark(DeviceConnection port) {
        this.port = port;
        Thread reader = new Thread(this::read, "bench-serial-reader");
        reader.setDaemon(true);
        reader.start();
    }

    public static void main(String[] args) throws Exception {
        int commands = args.length > 0 ? Integer.parseInt(args[0]) : 600;
        Path dir = Files.createTempDirectory("glovearm-bench");
        // Unbounded catch-up: over a run emulated time equals wall time, so a rate per wall
        // second is a rate over the emulated line even when the shared host stalls the emulator.
        EmulatedBoard board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), 1.0, 1e9);
        try {
            DeviceConnection port = new SerialPortOpener(board.link().toString(), 9600).open();
            SerialLinkBenchmark bench = new SerialLinkBenchmark(port);
            bench.settle();
            System.out.printf("%-15s %-7s %8s %8s %9s %9s %9s%n", "mode", "lines", "commands", "cmd/s",
                    "lat p50", "lat p99", "lat max");
            for (boolean longest : new boolean[] {true, false}) {
                byte[][] lines = lines(commands, longest, new Random(13));
                bench.report("stop-and-wait", longest, bench.stopAndWait(lines));
                bench.report("streaming", longest, bench.streaming(lines));
            }
            port.close();
        } finally {
            board.close();
            Files.deleteIfExists(dir.resolve("eeprom.bin"));
            Files.deleteIfExists(dir);
        }
    }

    /** Wall time and per-command latencies (ns) of one run. */
    private record Run(long totalNs, long[] latencyNs) {
    }

    private static byte[][] lines(int n, boolean longest, Random random) {
        byte[][] lines = new byte[n][];
        for (int i = 0; i < n; i++) {
            int lo = longest ? 100 : 0;
            lines[i] = ArmCommandCodec.encodeLine(new ArmCommand(lo + random.nextInt(181 - lo),
                    lo + random.nextInt(181 - lo), lo + random.nextInt(181 - lo)));
        }
        return lines;
    }

    /** Reads away the banner and switches off the command timeout so pauses between runs are quiet. */
    private void settle() throws IOException, InterruptedException {
        send("$0=0\n".getBytes(StandardCharsets.US_ASCII));
        while (!"ok".equals(nextReply())) {
            // banner, settings message
        }
    }

    private Run stopAndWait(byte[][] lines) throws IOException, InterruptedException {
        long[] latency = new long[lines.length];
        long start = System.nanoTime();
        for (int i = 0; i < lines.length; i++) {
            send(lines[i]);
            long sentNs = System.nanoTime();
            expectOk(i);
            latency[i] = System.nanoTime() - sentNs;
        }
        return new Run(System.nanoTime() - start, latency);
    }

    private Run streaming(byte[][] lines) throws IOException, InterruptedException {
        long[] latency = new long[lines.length];
        long[] sentNs = new long[lines.length];
        ArrayDeque<Integer> inFlight = new ArrayDeque<>();
        int inFlightBytes = 0;
        int next = 0;
        int answered = 0;
        long start = System.nanoTime();
        while (answered < lines.length) {
            while (next < lines.length && inFlightBytes + lines[next].length <= STREAM_WINDOW_BYTES) {
                send(lines[next]);
                sentNs[next] = System.nanoTime();
                inFlight.add(lines[next].length);
                inFlightBytes += lines[next].length;
                next++;
            }
            expectOk(answered);
            latency[answered] = System.nanoTime() - sentNs[answered];
            inFlightBytes -= inFlight.remove();
            answered++;
        }
        return new Run(System.nanoTime() - start, latency);
    }

    private void expectOk(int i) throws InterruptedException {
        String reply = nextReply();
        if (!"ok".equals(reply)) {
            throw new IllegalStateException("command " + i + " answered " + reply);
        }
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

    private void report(String mode, boolean longest, Run run) {
        long[] sorted = run.latencyNs().clone();
        Arrays.sort(sorted);
        double rate = sorted.length / (run.totalNs() / 1e9);
        System.out.printf("%-15s %-7s %8d %8.1f %7.1fms %7.1fms %7.1fms%n", mode, longest ? "14 B" : "random",
                sorted.length, rate, ms(sorted[sorted.length / 2]), ms(sorted[(int) (sorted.length * 0.99)]),
                ms(sorted[sorted.length - 1]));
    }

    private static double ms(long ns) {
        return ns / 1e6;
    }

    private void read() {
        LineFramer framer = new LineFramer(128);
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                replies.add(line);
            }

            @Override
            public void onOverflow(long droppedBytes) {
                replies.add("overflow");
            }
        };
        try {
            framer.feedAll(port.input(), sink);
        } catch (IOException e) {
            // the port closed at the end of the run
        }
    }
}
