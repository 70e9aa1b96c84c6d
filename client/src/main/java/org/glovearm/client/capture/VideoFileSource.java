package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.glovearm.client.opencv.OpenCv;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;

/** A recorded video read with OpenCV (MJPEG AVI and whatever Debian's FFmpeg backend decodes). */
public final class VideoFileSource implements FrameSource {
    private final VideoCapture capture;
    private final Mat colour;
    private final int widthPx;
    private final int heightPx;
    private final double fps;
    private final long frameCount;

    public VideoFileSource(Path path) throws IOException {
        OpenCv.load();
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

    @Override
    public boolean read(Mat gray) {
        if (!capture.read(colour) || colour.empty()) {
            return false;
        }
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
