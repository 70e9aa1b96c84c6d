// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

/**
 * What the client asks of a camera. The frame rate is set and checked because tremor
 * (6..12 Hz) aliases into the band the controller passes when frames come slowly or unevenly.
 *
 * @param device       a V4L2 index ({@code 0}) or device path ({@code /dev/video0}); {@code rpicam}
 *                     (or {@code rpicam:N} for the Pi's camera N) for a camera module through
 *                     rpicam-vid; {@code gst:PIPELINE} for a GStreamer pipeline ending in appsink
 * @param fourcc       pixel format asked for, e.g. {@code MJPG} (USB 2 cameras reach 30 fps at
 *                     640x480 only compressed), or empty to keep the camera's own (V4L2 only)
 * @param exposure     manual exposure, or NaN to leave auto exposure on: the V4L2 driver's units,
 *                     or rpicam-vid's shutter time in microseconds
 * @param gain         manual analogue gain (V4L2's gain control, rpicam-vid's {@code --gain}), or
 *                     NaN to leave it automatic
 */
public record CameraSettings(String device, int widthPx, int heightPx, double fps, String fourcc, double exposure,
        double gain) {
    /** The prefix of a GStreamer pipeline in {@link #device}. */
    public static final String GSTREAMER_PREFIX = "gst:";
    /** {@link #device} of the Raspberry Pi's camera module (camera 0), reached through rpicam-vid. */
    public static final String RPICAM = "rpicam";

    /** Without a manual gain. */
    public CameraSettings(String device, int widthPx, int heightPx, double fps, String fourcc, double exposure) {
        this(device, widthPx, heightPx, fps, fourcc, exposure, Double.NaN);
    }

    public CameraSettings {
        if (device == null || device.isBlank()) {
            throw new IllegalArgumentException("camera device is empty");
        }
        if (widthPx <= 0 || heightPx <= 0 || !(fps > 0)) {
            throw new IllegalArgumentException("camera size and frame rate must be positive, got "
                    + widthPx + "x" + heightPx + " at " + fps + " fps");
        }
        if (fourcc == null || !(fourcc.isEmpty() || fourcc.length() == 4)) {
            throw new IllegalArgumentException("pixel format must be four characters (e.g. MJPG) or empty, got "
                    + fourcc);
        }
        if (device.startsWith(GSTREAMER_PREFIX) && !device.contains("appsink")) {
            throw new IllegalArgumentException("a GStreamer pipeline must end in appsink (OpenCV reads frames there), got "
                    + device);
        }
        if (device.startsWith(RPICAM) && !device.matches(RPICAM + "(:\\d+)?")) {
            throw new IllegalArgumentException("the Pi camera is rpicam, or rpicam:N for camera N, not " + device);
        }
        if (!Double.isNaN(gain) && !(gain > 0)) {
            throw new IllegalArgumentException("camera gain must be positive, got " + gain);
        }
    }

    /** True when {@link #device} is an index rather than a path. */
    public boolean byIndex() {
        return device.chars().allMatch(Character::isDigit);
    }

    /** True for the Pi's camera module through rpicam-vid ({@code rpicam} or {@code rpicam:N}). */
    public boolean rpicam() {
        return device.equals(RPICAM) || device.matches(RPICAM + ":\\d+");
    }

    /** The Pi camera's number for rpicam-vid's {@code --camera} (0 unless {@code rpicam:N}). */
    public int rpicamIndex() {
        return device.equals(RPICAM) ? 0 : Integer.parseInt(device.substring(RPICAM.length() + 1));
    }

    /** True for a GStreamer pipeline ({@code gst:...}). */
    public boolean gstreamer() {
        return device.startsWith(GSTREAMER_PREFIX);
    }

    /** The pipeline of a {@code gst:} device, without the prefix. */
    public String gstreamerPipeline() {
        return device.substring(GSTREAMER_PREFIX.length()).trim();
    }

    public boolean manualGain() {
        return !Double.isNaN(gain);
    }

    public boolean manualExposure() {
        return !Double.isNaN(exposure);
    }
}
