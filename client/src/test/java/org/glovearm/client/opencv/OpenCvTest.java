// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.opencv;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

class OpenCvTest {
    @Test
    void loadingAgainIsHarmlessAndOpenCvWorks() {
        OpenCv.load();
        OpenCv.load();
        Mat m = Mat.zeros(3, 4, CvType.CV_8U);
        assertEquals(12, m.total());
        m.release();
    }

    @Test
    void aMissingLibraryNamesTheDebianPackage() {
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> OpenCv.loadFrom("opencv_java_not_here", "/nonexistent/libopencv_java_not_here.so"));
        assertTrue(e.getMessage().contains("apt-get install libopencv-java"), e.getMessage());
        assertTrue(e.getMessage().contains("/nonexistent/libopencv_java_not_here.so"), e.getMessage());
    }
}
