// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/** The capture thread's real-time priority, applied for real through chrt to a thread of this JVM. */
class RealtimePriorityTest {
    /** SCHED_RR in /proc's numbering. */
    private static final int SCHED_RR = 2;

    /**
     * Whether this process may use SCHED_RR at priority 7 at all, asked of the kernel directly
     * (the system call behind chrt, on a child): root without CAP_SYS_NICE (a container) may not,
     * a user with RLIMIT_RTPRIO of 7 or more may.
     */
    private static boolean kernelAllowsPriority7() throws Exception {
        Process p = new ProcessBuilder("chrt", "--rr", "7", "true").redirectErrorStream(true).start();
        p.getInputStream().readAllBytes();
        return p.waitFor() == 0;
    }

    /** {policy, rt_priority} of the calling thread, from /proc/thread-self/stat (fields 41 and 40). */
    private static int[] policyOfThisThread() throws Exception {
        String stat = Files.readString(Path.of("/proc/thread-self/stat"));
        String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        return new int[] {Integer.parseInt(f[41 - 3]), Integer.parseInt(f[40 - 3])};
    }

    @Test
    void onlyTheCallingThreadGetsThePolicyOrTheRefusalSaysHowToAllowIt() throws Exception {
        AtomicReference<Object[]> seen = new AtomicReference<>();
        // A thread of its own: the test runner's threads must keep their normal policy.
        Thread capture = new Thread(() -> {
            try {
                String refused = RealtimePriority.applyToCurrentThread(7);
                AtomicReference<int[]> child = new AtomicReference<>();
                Thread later = new Thread(() -> {
                    try {
                        child.set(policyOfThisThread());
                    } catch (Exception e) {
                        child.set(new int[] {-1, -1});
                    }
                }, "test-started-later");
                later.start();
                later.join(5_000);
                seen.set(new Object[] {refused, policyOfThisThread(), child.get()});
            } catch (Exception e) {
                seen.set(new Object[] {e});
            }
        }, "test-capture");
        capture.start();
        capture.join(10_000);
        Object[] r = seen.get();
        if (r[0] instanceof Exception e) {
            throw e;
        }
        int[] policy = (int[]) r[1];
        if (kernelAllowsPriority7()) {
            assertNull(r[0], "allowed, so it must take effect");
            assertEquals(SCHED_RR, policy[0]);
            assertEquals(7, policy[1]);
        } else {
            assertTrue(r[0] != null && ((String) r[0]).contains("LimitRTPRIO"), String.valueOf(r[0]));
            assertEquals(0, policy[1]);
        }
        assertEquals(0, ((int[]) r[2])[0], "a thread started later by it keeps SCHED_OTHER");
        assertEquals(0, policyOfThisThread()[0], "the test's own thread keeps SCHED_OTHER");
    }

    @Test
    void aPriorityOutsideTheKernelsRangeIsRefusedBeforeAnythingRuns() {
        assertThrows(IllegalArgumentException.class, () -> RealtimePriority.applyToCurrentThread(0));
        assertThrows(IllegalArgumentException.class, () -> RealtimePriority.applyToCurrentThread(100));
    }
}
