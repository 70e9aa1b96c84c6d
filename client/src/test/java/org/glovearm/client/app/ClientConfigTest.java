// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.glovearm.client.capture.CameraSettings;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ClientConfigTest {
    @TempDir
    Path dir;

    @Test
    void defaultsAreTheUsualPiCameraAndNoLinks() {
        ClientConfig c = ClientConfig.defaults();
        CameraSettings cam = c.camera();
        assertEquals("0", cam.device());
        assertEquals(640, cam.widthPx());
        assertEquals(30, cam.fps());
        assertFalse(cam.manualExposure());
        assertFalse(c.isSet("serial.port"));
        assertEquals(9600, c.integer("serial.baud"));
        assertEquals("default", c.origin("camera.fps"));
    }

    @Test
    void theFileOverridesDefaultsAndTheCommandLineOverridesTheFile() throws IOException {
        Path f = dir.resolve("client.properties");
        Files.writeString(f, "# a comment\ncamera.fps = 15\nserial.port=/dev/ttyACM0\ncamera.exposure=120\n");
        ClientConfig c = ClientConfig.load(f).override("camera.fps", 25).override("serial.baud", null);
        assertEquals(25, c.camera().fps());
        assertEquals("command line", c.origin("camera.fps"));
        assertEquals("/dev/ttyACM0", c.string("serial.port"));
        assertEquals(f.toString(), c.origin("serial.port"));
        assertEquals(120, c.camera().exposure());
        assertEquals(9600, c.integer("serial.baud"), "a null override leaves the value alone");
    }

    @Test
    void anUnknownKeyInTheFileIsRefusedByName() throws IOException {
        Path f = dir.resolve("typo.properties");
        Files.writeString(f, "camera.fsp=30\n");
        IOException e = assertThrows(IOException.class, () -> ClientConfig.load(f));
        assertTrue(e.getMessage().contains("unknown key 'camera.fsp'"), e.getMessage());
    }

    @Test
    void aBadValueNamesItsKeyAndWhereItCameFrom() throws IOException {
        Path f = dir.resolve("bad.properties");
        Files.writeString(f, "camera.width=wide\nvideo.fast=yes\n");
        ClientConfig c = ClientConfig.load(f);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, c::camera);
        assertTrue(e.getMessage().contains("camera.width = 'wide' (from " + f + ") is not a whole number"),
                e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> c.flag("video.fast"));
        assertTrue(e.getMessage().contains("is not true or false"), e.getMessage());
    }

    @Test
    void aMissingFileIsAPlainError() {
        IOException e = assertThrows(IOException.class, () -> ClientConfig.load(dir.resolve("nope.properties")));
        assertTrue(e.getMessage().contains("does not exist"), e.getMessage());
    }

    @Test
    void everyKeyHasACheckAndTheDefaultsPassIt() {
        ClientConfig.defaults().validate();
    }

    @Test
    void validateChecksValuesNoRunReads() throws IOException {
        Path f = dir.resolve("bad.properties");
        Files.writeString(f, "camera.fourcc=MJPEG\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, ClientConfig.load(f)::validate);
        assertEquals("config camera.fourcc = 'MJPEG' (from " + f + ") is not four characters (e.g. MJPG or YUYV) or"
                + " empty", e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("serial.baud", 4800).validate());
        assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("realtime.priority", 100).validate());
        assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("vision.detector", "fast").validate());
        assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("server.token", "a b").validate());
        ClientConfig.defaults().override("serial.baud", 115200).override("calibration.range", "12..250").validate();
    }
}
