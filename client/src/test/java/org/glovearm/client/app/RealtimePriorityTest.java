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

    private static boolean root() throws Exception {
        return Files.readAllLines(Path.of("/proc/self/status")).stream()
                .anyMatch(l -> l.matches("Uid:\\s+0\\s.*"));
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
        if (root()) {
            assertNull(r[0], "root may raise it");
            assertEquals(SCHED_RR, policy[0]);
            assertEquals(7, policy[1]);
        } else {
            assertTrue(((String) r[0]).contains("LimitRTPRIO"), (String) r[0]);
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
