// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

/**
 * What the client asks of a V4L2 camera. The frame rate is set and checked because tremor
 * (6..12 Hz) aliases into the band the controller passes when frames come slowly or unevenly.
 *
 * @param device       a V4L2 index ({@code 0}) or device path ({@code /dev/video0})
 * @param fourcc       pixel format asked for, e.g. {@code MJPG} (USB 2 cameras reach 30 fps at
 *                     640x480 only compressed), or empty to keep the camera's own
 * @param exposure     manual exposure in the driver's units, or NaN to leave auto exposure on
 */
public record CameraSettings(String device, int widthPx, int heightPx, double fps, String fourcc, double exposure) {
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
    }

    /** True when {@link #device} is an index rather than a path. */
    public boolean byIndex() {
        return device.chars().allMatch(Character::isDigit);
    }

    public boolean manualExposure() {
        return !Double.isNaN(exposure);
    }
}
