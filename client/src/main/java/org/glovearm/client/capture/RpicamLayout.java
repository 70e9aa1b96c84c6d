// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

/**
 * The byte layout of one frame that {@code rpicam-vid --codec yuv420 -o -} writes, as read in
 * rpicam-apps' own source: with codec yuv420 the "null" encoder ({@code encoder/null_encoder.cpp})
 * hands the ISP's output buffer to the output unchanged, {@code config.frameSize} bytes mapped
 * whole ({@code core/rpicam_app.cpp}, {@code setupCapture}), so each row carries the stream's
 * stride, not the width. The planes follow one another as rpicam-apps' own YUV420 writer walks
 * them ({@code image/yuv.cpp}): Y at 0 with {@code stride} bytes a row for {@code height} rows,
 * then U and V with {@code stride / 2} bytes a row for {@code height / 2} rows each. The stride is
 * left to libcamera ({@code config.stride = 0} before validation), whose Raspberry Pi back ends
 * align output rows to 64 bytes ({@code PISP_BACK_END_OUTPUT_MAX_ALIGN}; the bcm2835 ISP likewise:
 * 780 px wide comes out 832 bytes a row, rpicam-apps issue #188). Pure arithmetic, tested alone.
 */
public record RpicamLayout(int widthPx, int heightPx) {
    /** Bytes a Y row is aligned to by the Pi's ISP. */
    public static final int ROW_ALIGN_BYTES = 64;

    public RpicamLayout {
        if (widthPx <= 0 || heightPx <= 0 || widthPx % 2 != 0 || heightPx % 2 != 0) {
            // rpicam-apps itself refuses odd sizes for YUV420 (image/yuv.cpp: "both width and height must be even").
            throw new IllegalArgumentException("rpicam-vid's YUV420 needs an even width and height, got "
                    + widthPx + "x" + heightPx);
        }
    }

    /** Bytes from the start of one Y row to the next. */
    public int yStrideBytes() {
        return (widthPx + ROW_ALIGN_BYTES - 1) / ROW_ALIGN_BYTES * ROW_ALIGN_BYTES;
    }

    /** Bytes of the Y plane, padding included: the grey frame is its first {@link #widthPx} of each row. */
    public int yPlaneBytes() {
        return yStrideBytes() * heightPx;
    }

    /** Bytes of the U plane, as of the V plane. */
    public int chromaPlaneBytes() {
        return yStrideBytes() / 2 * (heightPx / 2);
    }

    /** Bytes of one whole frame on the pipe: Y, U, V. */
    public int frameBytes() {
        return yPlaneBytes() + 2 * chromaPlaneBytes();
    }

    /** True when rows carry padding past the width. */
    public boolean padded() {
        return yStrideBytes() != widthPx;
    }
}
