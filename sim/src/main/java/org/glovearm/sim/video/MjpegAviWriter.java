// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.io.ByteArrayOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * Writes 8-bit grey frames as Motion-JPEG in an AVI (RIFF) file, the format cheap webcams deliver
 * and OpenCV's {@code VideoCapture} reads. Pure Java (ImageIO's JPEG encoder) so the simulator
 * needs no native library; the encoder is deterministic, so a spec always gives the same file.
 *
 * <p>Layout: {@code RIFF AVI [LIST hdrl [avih] [LIST strl [strh] [strf]]] [LIST movi [00dc]...]
 * [idx1]}; sizes and frame counts are patched in by {@link #close()}.
 */
public final class MjpegAviWriter implements Closeable {
    private static final int AVIF_HASINDEX = 0x10;
    private static final int AVIIF_KEYFRAME = 0x10;

    private final RandomAccessFile file;
    private final int widthPx;
    private final int heightPx;
    private final int fps;
    private final ImageWriter jpeg;
    private final ImageWriteParam jpegParams;
    private final BufferedImage image;
    private final List<long[]> index = new ArrayList<>(); // {offset from 'movi', size}
    private final long moviListPos;
    private int maxFrameBytes;

    public MjpegAviWriter(Path path, int widthPx, int heightPx, int fps, float quality) throws IOException {
        this.file = new RandomAccessFile(path.toFile(), "rw");
        file.setLength(0);
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.fps = fps;
        this.jpeg = ImageIO.getImageWritersByFormatName("jpeg").next();
        this.jpegParams = jpeg.getDefaultWriteParam();
        jpegParams.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
        jpegParams.setCompressionQuality(quality);
        this.image = new BufferedImage(widthPx, heightPx, BufferedImage.TYPE_BYTE_GRAY);
        writeHeaders(0, 0);
        this.moviListPos = file.getFilePointer();
        fourcc("LIST");
        int32(0); // patched
        fourcc("movi");
    }

    /** Appends a frame of {@code width * height} grey bytes, row-major. */
    public void write(byte[] gray) throws IOException {
        if (gray.length != widthPx * heightPx) {
            throw new IllegalArgumentException("frame has " + gray.length + " bytes, expected " + widthPx * heightPx);
        }
        byte[] pixels = ((DataBufferByte) image.getRaster().getDataBuffer()).getData();
        System.arraycopy(gray, 0, pixels, 0, gray.length);
        ByteArrayOutputStream encoded = new ByteArrayOutputStream(64 * 1024);
        try (MemoryCacheImageOutputStream out = new MemoryCacheImageOutputStream(encoded)) {
            jpeg.setOutput(out);
            jpeg.write(null, new IIOImage(image, null, null), jpegParams);
        }
        byte[] frame = encoded.toByteArray();
        index.add(new long[] {file.getFilePointer() - (moviListPos + 8), frame.length});
        fourcc("00dc");
        int32(frame.length);
        file.write(frame);
        if ((frame.length & 1) == 1) {
            file.write(0);
        }
        maxFrameBytes = Math.max(maxFrameBytes, frame.length);
    }

    public int framesWritten() {
        return index.size();
    }

    @Override
    public void close() throws IOException {
        try {
            long moviEnd = file.getFilePointer();
            fourcc("idx1");
            int32(index.size() * 16);
            for (long[] entry : index) {
                fourcc("00dc");
                int32(AVIIF_KEYFRAME);
                int32((int) entry[0]);
                int32((int) entry[1]);
            }
            long end = file.getFilePointer();
            file.seek(moviListPos + 4);
            int32((int) (moviEnd - moviListPos - 8));
            file.seek(0);
            writeHeaders(end - 8, index.size());
        } finally {
            jpeg.dispose();
            file.close();
        }
    }

    private void writeHeaders(long riffSize, int frames) throws IOException {
        fourcc("RIFF");
        int32((int) riffSize);
        fourcc("AVI ");
        fourcc("LIST");
        int32(4 + (8 + 56) + (8 + 4 + (8 + 56) + (8 + 40)));
        fourcc("hdrl");
        fourcc("avih");
        int32(56);
        int32(1_000_000 / fps); // microseconds per frame
        int32(maxFrameBytes * fps); // max bytes per second
        int32(0); // padding granularity
        int32(AVIF_HASINDEX);
        int32(frames);
        int32(0); // initial frames
        int32(1); // streams
        int32(maxFrameBytes);
        int32(widthPx);
        int32(heightPx);
        for (int i = 0; i < 4; i++) {
            int32(0);
        }
        fourcc("LIST");
        int32(4 + (8 + 56) + (8 + 40));
        fourcc("strl");
        fourcc("strh");
        int32(56);
        fourcc("vids");
        fourcc("MJPG");
        int32(0); // flags
        int32(0); // priority and language
        int32(0); // initial frames
        int32(1); // scale
        int32(fps); // rate: fps = rate / scale
        int32(0); // start
        int32(frames);
        int32(maxFrameBytes);
        int32(-1); // quality: default
        int32(0); // sample size: varies
        int32(0); // rcFrame left, top
        int32((heightPx << 16) | widthPx); // rcFrame right, bottom
        fourcc("strf");
        int32(40);
        int32(40); // BITMAPINFOHEADER size
        int32(widthPx);
        int32(heightPx);
        int32((24 << 16) | 1); // planes 1, 24 bits per pixel once decoded
        fourcc("MJPG");
        int32(widthPx * heightPx * 3);
        for (int i = 0; i < 4; i++) {
            int32(0);
        }
    }

    private void fourcc(String code) throws IOException {
        file.writeBytes(code);
    }

    private void int32(int v) throws IOException {
        file.write(v & 0xff);
        file.write((v >>> 8) & 0xff);
        file.write((v >>> 16) & 0xff);
        file.write((v >>> 24) & 0xff);
    }
}
