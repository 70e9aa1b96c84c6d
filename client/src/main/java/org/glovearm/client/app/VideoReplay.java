package org.glovearm.client.app;

import java.io.IOException;
import org.glovearm.client.capture.FrameSource;
import org.opencv.core.Mat;

/**
 * Runs every frame of a source through a pipeline, stamping each with its video time
 * ({@code frame * 1000 / fps} ms) so a replay is deterministic whatever the machine's speed.
 * Paced replays also wait for each frame's wall-clock slot, as a camera would deliver them.
 */
public final class VideoReplay {
    /** Sees each frame after the pipeline has processed it, with the grey frame still valid. */
    @FunctionalInterface
    public interface FrameListener {
        void onFrame(Mat gray, FrameResult result) throws IOException;
    }

    private VideoReplay() {
    }

    /** Replays {@code source}; returns the number of frames processed. */
    public static long run(FrameSource source, ClientPipeline pipeline, boolean paced, FrameListener listener)
            throws IOException, InterruptedException {
        Mat gray = new Mat();
        try {
            long periodNs = (long) (1e9 / source.fps());
            long startNs = System.nanoTime();
            long k = 0;
            for (; source.read(gray); k++) {
                long tMs = Math.round(k * 1000.0 / source.fps());
                listener.onFrame(gray, pipeline.process(gray, tMs));
                if (paced) {
                    long waitNs = startNs + (k + 1) * periodNs - System.nanoTime();
                    if (waitNs > 0) {
                        Thread.sleep(waitNs / 1_000_000, (int) (waitNs % 1_000_000));
                    }
                }
            }
            return k;
        } finally {
            gray.release();
        }
    }
}
