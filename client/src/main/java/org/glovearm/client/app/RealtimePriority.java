// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Puts the calling thread, and only it (not the threads it starts later), under the kernel's real-time round-robin policy
 * ({@code SCHED_RR}) at a given priority, as robot control loops commonly do: when a frame is
 * ready the capture thread then takes a core at once instead of waiting out another program's
 * time slice (several milliseconds on a busy 2-core machine, docs/benchmarks.md). It is safe for
 * this loop because the loop sleeps most of each frame (about 0.3 ms of work every 33 ms), and
 * the kernel's real-time throttling still keeps 5% of each second for everyone else.
 *
 * <p>Java has no API for it, so the thread's id is read from {@code /proc/thread-self} and
 * {@code chrt} (util-linux, on every Debian and Raspberry Pi OS) is asked to apply it. Raising
 * the priority needs root or a real-time limit ({@code LimitRTPRIO=} in the systemd unit, or
 * {@code ulimit -r}); without one it fails and the loop runs at normal priority, which works,
 * only with a longer tail of latency.
 */
final class RealtimePriority {
    /** The policy's priority range on Linux. */
    static final int MIN = 1;
    static final int MAX = 99;
    private static final long CHRT_TIMEOUT_MS = 2_000;

    private RealtimePriority() {
    }

    /**
     * Applies {@code priority} to the calling thread; returns null when it took effect, else why
     * not, in words for the log.
     */
    static String applyToCurrentThread(int priority) {
        requireInRange(priority);
        String tid;
        try {
            tid = Files.readSymbolicLink(Path.of("/proc/thread-self")).getFileName().toString();
        } catch (IOException | UnsupportedOperationException e) {
            return "no /proc/thread-self to name this thread (" + e.getMessage() + ")";
        }
        // Reset on fork: threads this one starts later (a preview window's, say) stay normal.
        return run(List.of("chrt", "--rr", "--reset-on-fork", "--pid", Integer.toString(priority), tid));
    }

    /** Refuses a priority the kernel's policy does not have, before any thread runs with it. */
    static void requireInRange(int priority) {
        if (priority < MIN || priority > MAX) {
            throw new IllegalArgumentException("real-time priority " + priority + " is outside " + MIN + ".." + MAX);
        }
    }

    private static String run(List<String> command) {
        try {
            Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
            p.getOutputStream().close();
            if (!p.waitFor(CHRT_TIMEOUT_MS, TimeUnit.MILLISECONDS)) {
                p.destroyForcibly();
                return "chrt did not answer within " + CHRT_TIMEOUT_MS + " ms";
            }
            String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
            return p.exitValue() == 0 ? null : "chrt refused: " + said
                    + " (allow it with LimitRTPRIO= in the systemd unit, or ulimit -r)";
        } catch (IOException e) {
            return "chrt could not run: " + e.getMessage() + " (apt-get install util-linux)";
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "interrupted while setting the priority";
        }
    }
}
