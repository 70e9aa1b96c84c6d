package org.glovearm.sim.video;

import java.util.List;

/**
 * The videos committed under test-videos/: each named trajectory at least once, every fault the
 * detector must survive, and three resolutions. Short (2 s) to stay within the repository's 5 MB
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
                SceneSpec.of("circle_640x480_occluded", Trajectory.CIRCLE, 640, 480, FRAMES, 8).withOccludedLed(3));
    }

    /** The committed spec of that name. */
    public static SceneSpec named(String name) {
        return committed().stream().filter(s -> s.name().equals(name)).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no video named " + name));
    }
}
