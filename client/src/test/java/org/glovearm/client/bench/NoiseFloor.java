// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.Arrays;
import java.util.Locale;

/**
 * The machine's own latency tail, measured beside the client in the same minutes
 * (scripts/client-benchmark.sh): a fixed task sized to take about as long as one frame's work,
 * run once a frame period and timed on the wall clock. Its work never changes and makes no system
 * call, so whatever its p99 shows above its p50 is what the machine did to it (other programs,
 * the hypervisor, memory shared with other machines), not work. Two tasks, so the kind of slowness
 * shows: pure arithmetic in registers, and half that arithmetic plus one sweep of a buffer of
 * {@code MEMORY_KB} (about what a frame's work touches). Run at the client's priority.
 *
 * <p>Usage: {@code NoiseFloor SECONDS PERIOD_MS WORK_US MEMORY_KB}; prints a line per task.
 */
public final class NoiseFloor {
    private NoiseFloor() {
    }

    public static void main(String[] args) throws InterruptedException {
        double seconds = Double.parseDouble(args[0]);
        long periodNs = (long) (Double.parseDouble(args[1]) * 1e6);
        double workUs = Double.parseDouble(args[2]);
        byte[] memory = new byte[Integer.parseInt(args[3]) * 1024];
        long computeRounds = calibrate(workUs);
        long mixedRounds = computeRounds / 2; // half the arithmetic, and the sweep
        int samples = (int) (seconds * 1e9 / periodNs);
        long[] computeNs = new long[samples];
        long[] mixedNs = new long[samples];
        long sink = 0;
        long next = System.nanoTime();
        for (int i = 0; i < samples; i++) {
            next += periodNs;
            Thread.sleep(Math.max(0, (next - System.nanoTime()) / 1_000_000));
            long t0 = System.nanoTime();
            sink += work(computeRounds, i, new byte[0]);
            long t1 = System.nanoTime();
            sink += work(mixedRounds, i, memory);
            computeNs[i] = t1 - t0;
            mixedNs[i] = System.nanoTime() - t1;
        }
        print("arithmetic, " + workUs + " us back to back", periodNs, computeNs, sink);
        print("half of it + a sweep of " + memory.length / 1024 + " KB", periodNs, mixedNs, sink);
    }

    private static void print(String task, long periodNs, long[] ns, long sink) {
        long[] s = Arrays.stream(ns).sorted().toArray();
        System.out.printf(Locale.ROOT, "noise floor, a fixed task (%s) every %.1f ms: p50 %.1f us, p90 %.1f us,"
                        + " p99 %.1f us, max %.1f us over %d runs (%d)%n", task, periodNs / 1e6, at(s, 50),
                at(s, 90), at(s, 99), s[s.length - 1] / 1e3, s.length, sink & 1);
    }

    /** Rounds of arithmetic that take {@code workUs} back to back, once the JIT has compiled them. */
    private static long calibrate(double workUs) {
        byte[] none = new byte[0];
        long rounds = 1_000;
        long bestNs = 0;
        while (bestNs < workUs * 250) { // until one measurement spans a quarter of the goal
            rounds *= 2;
            bestNs = Long.MAX_VALUE;
            for (int i = 0; i < 20; i++) {
                long t0 = System.nanoTime();
                work(rounds, i, none);
                bestNs = Math.min(bestNs, System.nanoTime() - t0);
            }
        }
        return Math.max(1, (long) (rounds * workUs * 1e3 / bestNs));
    }

    /**
     * A chain of dependent multiply-adds (fixed work the JIT cannot skip or shorten), then one
     * write to every cache line of {@code memory}.
     */
    private static long work(long rounds, long seed, byte[] memory) {
        long x = seed;
        for (long r = 0; r < rounds; r++) {
            x = x * 6364136223846793005L + 1442695040888963407L;
        }
        for (int i = 0; i < memory.length; i += 64) {
            memory[i] += (byte) x;
        }
        return memory.length == 0 ? x : x + memory[(int) (seed & 63) % memory.length];
    }

    private static double at(long[] sorted, double p) {
        int rank = (int) Math.ceil(p / 100 * sorted.length);
        return sorted[Math.max(0, Math.min(sorted.length - 1, rank - 1))] / 1e3;
    }
}
