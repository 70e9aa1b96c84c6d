// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Compares what a camera was asked for with what it reports after the request, and says in plain
 * words what it did not honour. Pure logic, so the wording is tested without a camera.
 */
public final class CameraCheck {
    /** A frame rate within 0.5 fps of the request is honoured (drivers report 29.97 for 30). */
    static final double FPS_TOLERANCE = 0.5;

    private CameraCheck() {
    }

    /** The settings a camera reports back; NaN where the driver reports nothing. */
    public record Reported(int widthPx, int heightPx, double fps, String fourcc) {
    }

    /** One plain-words line per setting the camera did not take; empty when it took them all. */
    public static List<String> mismatches(CameraSettings asked, Reported got) {
        List<String> problems = new ArrayList<>();
        if (asked.widthPx() != got.widthPx() || asked.heightPx() != got.heightPx()) {
            problems.add(String.format(Locale.ROOT,
                    "camera %s gives %dx%d instead of the %dx%d asked for; pick a size it lists in"
                            + " `v4l2-ctl --list-formats-ext`", asked.device(), got.widthPx(), got.heightPx(),
                    asked.widthPx(), asked.heightPx()));
        }
        if (Double.isNaN(got.fps()) || got.fps() <= 0) {
            problems.add(String.format(Locale.ROOT, "camera %s does not report its frame rate; %.0f fps asked for"
                    + " is not confirmed, watch the measured rate in the log", asked.device(), asked.fps()));
        } else if (Math.abs(got.fps() - asked.fps()) > FPS_TOLERANCE) {
            problems.add(String.format(Locale.ROOT, "camera %s runs at %.1f fps instead of %.1f: hand tremor"
                    + " aliases at low frame rates; try pixel format MJPG, a smaller size, or more light so"
                    + " auto exposure does not lengthen frames", asked.device(), got.fps(), asked.fps()));
        }
        if (!asked.fourcc().isEmpty() && !asked.fourcc().equals(got.fourcc())) {
            problems.add(String.format(Locale.ROOT, "camera %s uses pixel format %s instead of %s",
                    asked.device(), got.fourcc().isEmpty() ? "(unknown)" : got.fourcc(), asked.fourcc()));
        }
        return problems;
    }

    /** The four characters packed in OpenCV's FOURCC property value. */
    public static String fourccText(double packed) {
        int v = (int) packed;
        if (v == 0) {
            return "";
        }
        StringBuilder b = new StringBuilder(4);
        for (int i = 0; i < 4; i++) {
            b.append((char) ((v >> (8 * i)) & 0xff));
        }
        return b.toString();
    }
}
