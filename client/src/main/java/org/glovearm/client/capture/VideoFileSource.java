// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.glovearm.client.base.Clock;
import org.glovearm.client.opencv.OpenCv;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;

/**
 * A recorded video read with OpenCV (MJPEG AVI and whatever Debian's FFmpeg backend decodes). A
 * recording that stops before the frames its header announces (truncated, or damaged so that
 * decoding fails), or that gives no frame at all, is an error, not an end: a replay of a third of
 * a file must not pass for a whole one.
 */
public final class VideoFileSource implements FrameSource {
    private final VideoCapture capture;
    private final Mat colour;
    private final int widthPx;
    private final int heightPx;
    private final double fps;
    private final long frameCount;
    private final Path path;
    private long framesRead;

    public VideoFileSource(Path path) throws IOException {
        OpenCv.load();
        this.path = path;
        if (!Files.isReadable(path)) {
            throw new IOException("video " + path + " does not exist or is not readable");
        }
        requireVideoContainer(path);
        // FFmpeg alone: left to choose, OpenCV also tries GStreamer and an image-sequence reader on
        // a file neither can read, and each prints native warnings before the one useful line.
        capture = new VideoCapture(path.toString(), Videoio.CAP_FFMPEG);
        colour = new Mat();
        if (!capture.isOpened()) {
            capture.release();
            throw new IOException("OpenCV cannot decode video " + path);
        }
        widthPx = (int) capture.get(Videoio.CAP_PROP_FRAME_WIDTH);
        heightPx = (int) capture.get(Videoio.CAP_PROP_FRAME_HEIGHT);
        double reported = capture.get(Videoio.CAP_PROP_FPS);
        fps = reported > 0 ? reported : 30;
        frameCount = (long) capture.get(Videoio.CAP_PROP_FRAME_COUNT);
    }

    /**
     * Refuses an empty file or one whose first bytes are no video container's (a text file, random
     * bytes, a truncated copy), with a plain message, before OpenCV sees it.
     */
    static void requireVideoContainer(Path path) throws IOException {
        byte[] head = new byte[HEAD_BYTES];
        int n;
        try (InputStream in = Files.newInputStream(path)) {
            n = in.readNBytes(head, 0, head.length);
        }
        if (n == 0) {
            throw new IOException("video " + path + " is empty (0 bytes)");
        }
        if (container(Arrays.copyOf(head, n)) == null) {
            throw new IOException("video " + path + " is not a video file: its first bytes are none of a known"
                    + " container's (" + CONTAINERS + ")");
        }
    }

    private static final int HEAD_BYTES = 377; // two MPEG-TS packets and a sync byte
    static final String CONTAINERS = "AVI, MP4/MOV, Matroska/WebM, Ogg, FLV, ASF/WMV, MPEG-PS, MPEG-TS";

    /** The container the header {@code b} starts, or null when it is none this reader knows. */
    static String container(byte[] b) {
        if (startsWith(b, 0, "RIFF") && startsWith(b, 8, "AVI ")) {
            return "AVI";
        }
        if (startsWith(b, 4, "ftyp") || startsWith(b, 4, "moov") || startsWith(b, 4, "mdat")
                || startsWith(b, 4, "wide") || startsWith(b, 4, "free")) {
            return "MP4/MOV";
        }
        if (startsWith(b, 0, new int[] {0x1A, 0x45, 0xDF, 0xA3})) {
            return "Matroska/WebM";
        }
        if (startsWith(b, 0, "OggS")) {
            return "Ogg";
        }
        if (startsWith(b, 0, "FLV")) {
            return "FLV";
        }
        if (startsWith(b, 0, new int[] {0x30, 0x26, 0xB2, 0x75, 0x8E, 0x66, 0xCF, 0x11})) {
            return "ASF/WMV";
        }
        if (startsWith(b, 0, new int[] {0x00, 0x00, 0x01, 0xBA})) {
            return "MPEG-PS";
        }
        if (b.length > 376 && b[0] == 0x47 && b[188] == 0x47 && b[376] == 0x47) {
            return "MPEG-TS";
        }
        return null;
    }

    private static boolean startsWith(byte[] b, int at, String ascii) {
        int[] want = ascii.chars().toArray();
        return startsWith(b, at, want);
    }

    private static boolean startsWith(byte[] b, int at, int[] want) {
        if (b.length < at + want.length) {
            return false;
        }
        for (int i = 0; i < want.length; i++) {
            if ((b[at + i] & 0xFF) != want[i]) {
                return false;
            }
        }
        return true;
    }

    /**
     * @return false at the end of a recording read whole
     * @throws IOException when it ends before the frames it announces, or gives none
     */
    @Override
    public boolean read(Mat gray) throws IOException {
        if (!capture.read(colour) || colour.empty()) {
            if (framesRead < frameCount) {
                throw new IOException(String.format("video %s ends after %d of the %d frames it announces:"
                        + " truncated or damaged", path, framesRead, frameCount));
            }
            if (framesRead == 0) {
                throw new IOException("video " + path + " has no frame that can be decoded");
            }
            return false;
        }
        framesRead++;
        Grey.of(colour, gray);
        return true;
    }

    @Override
    public int widthPx() {
        return widthPx;
    }

    @Override
    public int heightPx() {
        return heightPx;
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public long frameCount() {
        return frameCount;
    }

    @Override
    public void close() {
        capture.release();
        colour.release();
    }

    /**
     * Opens the recording for the state machine: at its own frame rate when {@code paced}, else as
     * fast as frames can be processed.
     */
    public static FrameSourceFactory factory(Path path, boolean paced, Clock clock) {
        return FrameSourceFactory.of("video " + path, false, () -> {
            VideoFileSource file = new VideoFileSource(path);
            return paced ? new PacedSource(file, clock) : file;
        });
    }
}
