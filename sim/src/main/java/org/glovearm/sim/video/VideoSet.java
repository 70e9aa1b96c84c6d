// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import java.util.List;

/**
 * The videos committed under test-videos/: each named trajectory at least once, every fault the
 * detector must survive, and three resolutions. Short (2 s) to stay within the repository's 5.5 MB
 * budget; {@link GenerateVideos} writes longer ones on demand.
 */
public final class VideoSet {
    public static final int FRAMES = 60;

    private VideoSet() {
    }

    public static List<SceneSpec> committed() {
        return List.of(
                SceneSpec.of("rest_640x480", Trajectory.REST, 640, 480, FRAMES, 1).withNoise(2.6),
                SceneSpec.of("steps_320x240", Trajectory.STEPS, 320, 240, FRAMES, 2),
                SceneSpec.of("circle_640x480_ambient", Trajectory.CIRCLE, 640, 480, FRAMES, 3)
                        .withAmbient(50, 90, 0.15),
                SceneSpec.of("sweep_1280x720_blur", Trajectory.SWEEP, 1280, 720, 40, 4).withBlur(0.5),
                SceneSpec.of("depth_640x480", Trajectory.DEPTH, 640, 480, FRAMES, 5),
                SceneSpec.of("rotation_640x480", Trajectory.ROTATION, 640, 480, FRAMES, 6),
                SceneSpec.of("circle_640x480_stray", Trajectory.CIRCLE, 640, 480, FRAMES, 7).withStraySpot(),
                SceneSpec.of("circle_640x480_occluded", Trajectory.CIRCLE, 640, 480, FRAMES, 8).withOccludedLed(3),
                // Issue 15: the wrist's roll, the claw's pinch, a hand turning away past a stray light.
                SceneSpec.of("roll_320x240", Trajectory.ROLL, 320, 240, FRAMES, 9),
                SceneSpec.of("pinch_320x240", Trajectory.PINCH, 320, 240, FRAMES, 10),
                SceneSpec.of("turnaway_320x240_stray", Trajectory.TURN_AWAY, 320, 240, FRAMES, 11).withStraySpot());
    }

    /**
     * Videos never committed, generated on demand (the accuracy command and its test write them to
     * a temporary folder): the faults of the committed set combined, at other LED sizes, noise
     * levels, JPEG qualities and resolutions, so the detector is checked on scenes it was not tuned on.
     */
    public static List<SceneSpec> extended() {
        return List.of(
                SceneSpec.of("x_steps_320x240_stray", Trajectory.STEPS, 320, 240, FRAMES, 101).withStraySpot()
                        .withNoise(4),
                SceneSpec.of("x_circle_640x480_small_leds", Trajectory.CIRCLE, 640, 480, FRAMES, 102)
                        .withLedRadius(0.005).withNoise(3),
                SceneSpec.of("x_rotation_640x480_big_leds", Trajectory.ROTATION, 640, 480, FRAMES, 103)
                        .withLedRadius(0.016).withAmbient(40, 60, 0.1),
                SceneSpec.of("x_depth_800x600_noisy_jpeg", Trajectory.DEPTH, 800, 600, FRAMES, 104).withNoise(6)
                        .withJpegQuality(0.45f),
                SceneSpec.of("x_sweep_320x240_blur_stray", Trajectory.SWEEP, 320, 240, FRAMES, 105).withBlur(0.6)
                        .withStraySpot(),
                SceneSpec.of("x_circle_1280x720_all_faults", Trajectory.CIRCLE, 1280, 720, 40, 106)
                        .withAmbient(45, 80, 0.15).withNoise(3.5).withBlur(0.4).withStraySpot().withOccludedLed(1),
                SceneSpec.of("x_rotation_640x480_occluded_thumb", Trajectory.ROTATION, 640, 480, FRAMES, 107)
                        .withOccludedLed(0),
                SceneSpec.of("x_steps_320x240_fast_blur", Trajectory.STEPS, 320, 240, FRAMES, 108).withBlur(0.8)
                        .withAmbient(60, 100, 0.2),
                SceneSpec.of("x_steps_320x240_huge_leds", Trajectory.STEPS, 320, 240, FRAMES, 109).withLedRadius(0.025),
                SceneSpec.of("x_rotation_640x480_noise10", Trajectory.ROTATION, 640, 480, FRAMES, 110).withNoise(10));
    }

    /** The committed spec of that name. */
    public static SceneSpec named(String name) {
        return committed().stream().filter(s -> s.name().equals(name)).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no video named " + name));
    }
}
