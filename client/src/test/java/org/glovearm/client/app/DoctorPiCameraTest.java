// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.app.Doctor.Finding;
import org.glovearm.client.app.Doctor.Verdict;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.capture.PiCameraNodes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** doctor on a Pi: the camera module's V4L2 nodes are recognised, and rpicam-vid is looked for. */
class DoctorPiCameraTest {
    private final Doctor doctor = new Doctor(new Doctor.Timeouts(5_000, 300));

    @TempDir
    Path dir;

    /** A /sys/class/video4linux as a Pi 4 with a camera module and a USB webcam shows it. */
    private Path piSysfs() throws IOException {
        Path sys = dir.resolve("video4linux");
        node(sys, "video0", "unicam-image");
        node(sys, "video1", "unicam-embedded");
        node(sys, "video13", "bcm2835-isp0-output0");
        node(sys, "video20", "HD USB Camera: HD USB Camera");
        return sys;
    }

    private static void node(Path sys, String node, String name) throws IOException {
        Files.createDirectories(sys.resolve(node));
        Files.writeString(sys.resolve(node).resolve("name"), name + "\n");
    }

    @Test
    void theCameraModulesNodesAreFoundByDriverName() throws IOException {
        List<PiCameraNodes.Node> nodes = PiCameraNodes.find(piSysfs());
        assertEquals(List.of("video0", "video1", "video13"), nodes.stream().map(PiCameraNodes.Node::node).toList());
        assertEquals(List.of(true, true, false), nodes.stream().map(PiCameraNodes.Node::receiver).toList());
        assertEquals(List.of(), PiCameraNodes.find(dir.resolve("absent")));
    }

    @Test
    void aCameraModuleNodeAsV4l2CameraIsToldToUseRpicam() throws IOException {
        List<Finding> f = doctor.camera(new CameraSettings("/dev/video0", 640, 480, 30, "MJPG", Double.NaN), "", piSysfs());
        assertEquals(1, f.size());
        assertEquals(Verdict.FAIL, f.get(0).verdict());
        assertTrue(f.get(0).words().contains("/dev/video0 is a Raspberry Pi camera module's node (unicam-image)")
                && f.get(0).words().endsWith("use --camera rpicam"), f.get(0).words());
        List<Finding> byIndex = doctor.camera(new CameraSettings("13", 640, 480, 30, "MJPG", Double.NaN), "", piSysfs());
        assertTrue(byIndex.get(0).words().contains("(bcm2835-isp0-output0)"), byIndex.get(0).words());
    }

    @Test
    void aMissingV4l2CameraOnAPiWithACameraModuleNamesRpicam() throws IOException {
        List<Finding> f = doctor.camera(new CameraSettings("/dev/video-absent", 640, 480, 30, "MJPG", Double.NaN), "",
                piSysfs());
        assertEquals(Verdict.FAIL, f.get(0).verdict());
        assertTrue(f.get(0).words().endsWith("a Raspberry Pi camera module is attached (unicam-image): use --camera rpicam"),
                f.get(0).words());
    }

    @Test
    void aPiWithOnlyItsIspNodesIsNotSaidToHaveACameraModule() throws IOException {
        Path sys = dir.resolve("pi5");
        node(sys, "video20", "pispbe-input");
        List<Finding> f = doctor.camera(new CameraSettings("/dev/video-absent", 640, 480, 30, "MJPG", Double.NaN), "", sys);
        assertTrue(!f.get(0).words().contains("camera module is attached"), f.get(0).words());
    }

    @Test
    void rpicamWithoutTheToolSaysWhatToInstall() throws IOException {
        List<Finding> f = doctor.camera(new CameraSettings("rpicam", 640, 480, 30, "", Double.NaN),
                dir.toString(), piSysfs());
        assertEquals(1, f.size());
        assertEquals(Verdict.FAIL, f.get(0).verdict());
        assertTrue(f.get(0).words().contains("neither rpicam-vid nor libcamera-vid is installed")
                && f.get(0).words().contains("apt install rpicam-apps"), f.get(0).words());
    }
}
