// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

/**
 * Finds the V4L2 nodes a Raspberry Pi camera module brings up: those of the CSI receiver and the
 * ISPs ({@code unicam} on Pi 1-4, {@code rp1-cfe} on the Pi 5, {@code bcm2835-isp},
 * {@code pispbe}), named in {@code /sys/class/video4linux/NODE/name}. They carry raw sensor data
 * that libcamera configures through a media graph, not frames OpenCV's V4L2 backend can read: the
 * camera is reached with {@code --camera rpicam} instead.
 */
public final class PiCameraNodes {
    /** Where the kernel lists V4L2 nodes. */
    public static final Path SYSFS = Path.of("/sys/class/video4linux");
    private static final Set<String> DRIVER_PREFIXES = Set.of("unicam", "rp1-cfe", "bcm2835-isp", "pispbe");

    /** A V4L2 node ({@code video0}) and its name in sysfs. */
    public record Node(String node, String name) {
        /**
         * True for the CSI receiver's node, which exists only with a camera module connected; the
         * ISPs' nodes are there on every Pi 4 or 5, camera or not.
         */
        public boolean receiver() {
            return RECEIVER_PREFIXES.stream().anyMatch(name::startsWith);
        }
    }

    private static final Set<String> RECEIVER_PREFIXES = Set.of("unicam", "rp1-cfe");

    private PiCameraNodes() {
    }

    /** The Pi camera nodes under {@code sysfs} (a directory like {@link #SYSFS}), sorted; empty when none or unreadable. */
    public static List<Node> find(Path sysfs) {
        List<Node> found = new ArrayList<>();
        try (Stream<Path> nodes = Files.list(sysfs)) {
            for (Path dir : nodes.sorted().toList()) {
                Path nameFile = dir.resolve("name");
                if (!Files.isReadable(nameFile)) {
                    continue;
                }
                String name = Files.readString(nameFile).trim();
                if (DRIVER_PREFIXES.stream().anyMatch(name::startsWith)) {
                    found.add(new Node(dir.getFileName().toString(), name));
                }
            }
        } catch (IOException | SecurityException e) {
            return List.of(); // no sysfs (a container): nothing to recognise
        }
        return found;
    }

    /** The node of a V4L2 device setting: {@code 0} is {@code video0}, {@code /dev/video2} is {@code video2}. */
    public static String nodeOf(CameraSettings settings) {
        return settings.byIndex() ? "video" + settings.device() : Path.of(settings.device()).getFileName().toString();
    }
}
