// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RpicamLayoutTest {
    @Test
    void aWidthThatIsAMultipleOf64HasNoPadding() {
        RpicamLayout l = new RpicamLayout(640, 480);
        assertEquals(640, l.yStrideBytes());
        assertFalse(l.padded());
        assertEquals(640 * 480, l.yPlaneBytes());
        assertEquals(320 * 240, l.chromaPlaneBytes());
        assertEquals(640 * 480 * 3 / 2, l.frameBytes());
    }

    @Test
    void rowsOfOtherWidthsCarryTheIspStride() {
        // rpicam-apps issue #188: a 780x360 stream comes out 832 bytes a row.
        RpicamLayout l = new RpicamLayout(780, 360);
        assertTrue(l.padded());
        assertEquals(832, l.yStrideBytes());
        assertEquals(832 * 360 + 2 * 416 * 180, l.frameBytes());
        assertEquals(320, new RpicamLayout(300, 240).yStrideBytes());
        assertEquals(1280, new RpicamLayout(1280, 720).yStrideBytes());
    }

    @Test
    void oddOrEmptySizesAreRefusedAsRpicamAppsDoes() {
        assertThrows(IllegalArgumentException.class, () -> new RpicamLayout(641, 480));
        assertThrows(IllegalArgumentException.class, () -> new RpicamLayout(640, 481));
        assertThrows(IllegalArgumentException.class, () -> new RpicamLayout(0, 480));
    }
}
