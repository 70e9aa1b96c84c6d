package org.glovearm.client.capture;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.glovearm.client.vision.OpenCv;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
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
        capture = new VideoCapture(path.toString());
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
        if (colour.channels() == 1) {
            colour.copyTo(gray);
        } else {
            Imgproc.cvtColor(colour, gray, Imgproc.COLOR_BGR2GRAY);
        }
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
        return new FrameSourceFactory() {
            @Override
            public FrameSource open() throws IOException {
                VideoFileSource file = new VideoFileSource(path);
                return paced ? new PacedSource(file, clock) : file;
            }

            @Override
            public boolean live() {
                return false;
            }

            @Override
            public String describe() {
                return "video " + path;
            }
        };
    }
}
