// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class CameraCheckTest {
    private static final CameraSettings ASKED = new CameraSettings("/dev/video0", 640, 480, 30, "MJPG", Double.NaN);

    @Test
    void aCameraThatHonoursEverythingHasNoComplaint() {
        assertEquals(List.of(), CameraCheck.mismatches(ASKED, new CameraCheck.Reported(640, 480, 29.97, "MJPG")));
    }

    @Test
    void eachSettingNotHonouredIsOnePlainLine() {
        List<String> p = CameraCheck.mismatches(ASKED, new CameraCheck.Reported(320, 240, 15, "YUYV"));
        assertEquals(3, p.size(), p.toString());
        assertTrue(p.get(0).contains("gives 320x240 instead of the 640x480"), p.get(0));
        assertTrue(p.get(1).contains("runs at 15.0 fps instead of 30.0") && p.get(1).contains("tremor"), p.get(1));
        assertTrue(p.get(2).contains("pixel format YUYV instead of MJPG"), p.get(2));
    }

    @Test
    void anUnreportedFrameRateIsSaidToBeUnconfirmed() {
        List<String> p = CameraCheck.mismatches(ASKED, new CameraCheck.Reported(640, 480, 0, "MJPG"));
        assertEquals(1, p.size());
        assertTrue(p.get(0).contains("does not report its frame rate"), p.get(0));
    }

    @Test
    void fourccIsUnpackedLowByteFirst() {
        assertEquals("MJPG", CameraCheck.fourccText('M' | 'J' << 8 | 'P' << 16 | 'G' << 24));
        assertEquals("", CameraCheck.fourccText(0));
    }

    @Test
    void settingsRefuseNonsense() {
        assertThrows(IllegalArgumentException.class, () -> new CameraSettings("", 640, 480, 30, "", Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new CameraSettings("0", 0, 480, 30, "", Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new CameraSettings("0", 640, 480, 0, "", Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new CameraSettings("0", 640, 480, 30, "MJ", Double.NaN));
        assertTrue(new CameraSettings("2", 640, 480, 30, "", Double.NaN).byIndex());
        assertTrue(!new CameraSettings("/dev/video2", 640, 480, 30, "", Double.NaN).byIndex());
    }
}
