// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.control.SyntheticHand;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;

/**
 * The controller's per-frame cost in this thread's CPU time, beside JMH's wall-clock figure: on a
 * machine shared with other builds, wall time per call grows with the load while CPU time does
 * not. Same inputs as {@link FuzzyControllerBenchmark#controllerFrame}. Run by
 * scripts/benchmark-smoothing.sh --cpu-time.
 */
public final class FrameCpuTime {
    private static final int FRAMES = 1024;
    private static final int CALLS_PER_ROUND = 1_000_000;
    private static final int ROUNDS = 15;

    public static void main(String[] args) {
        SyntheticHand x = new SyntheticHand(Trajectory.SINE_1HZ, Noise.TYPICAL, 1);
        SyntheticHand y = new SyntheticHand(Trajectory.SINE_1HZ, Noise.TYPICAL, 2);
        double[] dx = new double[FRAMES];
        double[] dy = new double[FRAMES];
        for (int k = 0; k < FRAMES; k++) {
            dx[k] = x.measuredXNorm(k) * 1.5;
            dy[k] = -y.measuredXNorm(k) * 1.5;
        }
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        FuzzyArmController controller = FuzzyArmController.withDefaults();
        double[] nsPerFrame = new double[ROUNDS];
        long frame = 0;
        long sent = 0;
        for (int round = 0; round < ROUNDS; round++) {
            long start = threads.getCurrentThreadCpuTime();
            for (int i = 0; i < CALLS_PER_ROUND; i++, frame++) {
                int k = (int) (frame % FRAMES);
                if (controller.update(new HandSample(SyntheticHand.tMs(frame), TrackingStatus.OK, dx[k], dy[k], 0)).isPresent()) {
                    sent++;
                }
            }
            nsPerFrame[round] = (threads.getCurrentThreadCpuTime() - start) / (double) CALLS_PER_ROUND;
        }
        // The first rounds include JIT compilation: report the later ones.
        double[] measured = Arrays.copyOfRange(nsPerFrame, 5, ROUNDS);
        Arrays.sort(measured);
        System.out.printf(Locale.ROOT, "controller frame, CPU time: median %.0f ns, min %.0f ns, max %.0f ns over %d rounds of %d frames (%d commands sent)%n",
                measured[measured.length / 2], measured[0], measured[measured.length - 1], measured.length,
                CALLS_PER_ROUND, sent);
    }
}
