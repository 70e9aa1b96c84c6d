// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Map;
import org.glovearm.client.TestVideos;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoWriter;

/**
 * Test material for the Pi camera: a video's grey frames (exactly as {@link VideoFileSource} gives
 * them) written in rpicam-vid's YUV420 layout for the stand-in {@code client/src/test/rpicam/rpicam-vid};
 * row padding is filled with white and the chroma planes with a pattern, so a reader that took
 * either for picture would see false LEDs.
 */
public final class RpicamFrames {
    /** Padding bytes: as bright as an LED. */
    static final byte PAD = (byte) 255;

    private RpicamFrames() {
    }

    /** The directory holding the stand-in; put first on PATH. */
    public static Path standInDir() {
        return TestVideos.repoRoot().resolve("client/src/test/rpicam");
    }

    /** The stand-in's environment: its frames file and the log of its starts. */
    public static Map<String, String> standInEnv(Path frames, Path log) {
        return Map.of("GLOVEARM_STANDIN_FRAMES", frames.toString(), "GLOVEARM_STANDIN_LOG", log.toString());
    }

    /** Writes every frame of {@code video} to {@code out} in rpicam layout; returns the frame count. */
    public static int write(Path video, Path out) throws IOException {
        int n = 0;
        Mat gray = new Mat();
        try (VideoFileSource src = new VideoFileSource(video);
             OutputStream o = new BufferedOutputStream(Files.newOutputStream(out))) {
            RpicamLayout layout = new RpicamLayout(src.widthPx(), src.heightPx());
            byte[] frame = new byte[layout.frameBytes()];
            byte[] row = new byte[layout.widthPx()];
            while (src.read(gray)) {
                Arrays.fill(frame, 0, layout.yPlaneBytes(), PAD);
                for (int r = 0; r < layout.heightPx(); r++) {
                    gray.get(r, 0, row);
                    System.arraycopy(row, 0, frame, r * layout.yStrideBytes(), row.length);
                }
                for (int i = layout.yPlaneBytes(); i < frame.length; i++) {
                    frame[i] = (byte) (i * 7);
                }
                o.write(frame);
                n++;
            }
        } finally {
            gray.release();
        }
        return n;
    }

    /**
     * A copy of {@code video} cut to {@code crop} (MJPG, so lossy): the padded-row size the
     * committed videos, all multiples of 64 wide, do not have. Both the replay and the stand-in
     * read this copy, so they see the same frames.
     */
    public static void crop(Path video, Rect crop, Path out) throws IOException {
        Mat gray = new Mat();
        Mat colour = new Mat();
        try (VideoFileSource src = new VideoFileSource(video)) {
            VideoWriter w = new VideoWriter(out.toString(), VideoWriter.fourcc('M', 'J', 'P', 'G'), src.fps(),
                    new Size(crop.width, crop.height), true);
            if (!w.isOpened()) {
                throw new IOException("cannot write " + out);
            }
            while (src.read(gray)) {
                Imgproc.cvtColor(gray.submat(crop), colour, Imgproc.COLOR_GRAY2BGR);
                w.write(colour);
            }
            w.release();
        } finally {
            gray.release();
            colour.release();
        }
    }
}
