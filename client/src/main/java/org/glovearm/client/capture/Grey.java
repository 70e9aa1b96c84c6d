// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;

/** The one way a decoded frame becomes the detector's 8-bit grey frame, for every OpenCV source. */
final class Grey {
    private Grey() {
    }

    /** Writes {@code colour} as grey into {@code grey}: copied when it has one channel, else BGR to grey. */
    static void of(Mat colour, Mat grey) {
        if (colour.channels() == 1) {
            colour.copyTo(grey);
        } else {
            Imgproc.cvtColor(colour, grey, Imgproc.COLOR_BGR2GRAY);
        }
    }
}
