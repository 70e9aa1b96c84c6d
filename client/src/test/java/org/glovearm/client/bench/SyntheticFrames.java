// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.sim.video.SceneRenderer;
import org.glovearm.sim.video.SceneSpec;
import org.glovearm.sim.video.Trajectory;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * Glove frames rendered in memory (no codec) for benchmarks and soak tests: the hand going round
 * its circle with camera noise, one full period so the sequence loops without a jump.
 */
public final class SyntheticFrames {
    /** The circle takes 4 s; at 30 fps that is 120 frames. */
    public static final int LOOP_FRAMES = 120;

    private SyntheticFrames() {
    }

    /** {@code count} consecutive frames of a circling hand at {@code widthPx x heightPx}; release them when done. */
    public static List<Mat> circle(int widthPx, int heightPx, int count) {
        SceneSpec spec = SceneSpec.of("bench_" + widthPx + "x" + heightPx, Trajectory.CIRCLE, widthPx, heightPx,
                count, 11).withNoise(2.6);
        SceneRenderer renderer = new SceneRenderer(spec);
        byte[] pixels = new byte[widthPx * heightPx];
        List<Mat> frames = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            renderer.render(k, pixels);
            Mat m = new Mat(heightPx, widthPx, CvType.CV_8UC1);
            m.put(0, 0, pixels);
            frames.add(m);
        }
        return frames;
    }

    public static void release(List<Mat> frames) {
        frames.forEach(Mat::release);
    }
}
