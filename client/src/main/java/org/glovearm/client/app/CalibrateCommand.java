// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.FrameSourceFactory;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.capture.Cameras;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code calibrate}: a live report of what the detector sees, with advice, until five LEDs are steady. */
@Command(name = "calibrate", mixinStandardHelpOptions = true,
        description = {"Show what the detector sees and what to change, until five LEDs are found steadily.",
            "Reports LEDs, bright spots, LED size and brightness and the stretch range; --save writes the result"
                + " into the config file."})
final class CalibrateCommand implements Callable<Integer> {
    @Mixin
    SourceOptions source;

    @Option(names = "--save", description = "Write the result into the config file (--config, or /etc/glovearm/client.properties):"
            + " only its calibration.* lines and those of the camera options given here change, every other line"
            + " stays as it was; the file as it was is kept as FILE.bak. --video, --fast and --detector are not saved.")
    boolean save;

    @Option(names = "--seconds", defaultValue = "120", description = "Give up after this long (default: ${DEFAULT-VALUE}).")
    long seconds;

    @Option(names = "--steady-frames", defaultValue = "30", description = "Frames in a row with five clean LEDs that count as steady (default: ${DEFAULT-VALUE}).")
    int steadyFrames;

    @Override
    public Integer call() throws Exception {
        ClientConfig config = source.resolve().validate();
        Path file = source.configFile();
        if (save && file == null) {
            throw new IllegalArgumentException("--save needs a config file: give --config FILE");
        }
        OpenCv.load();
        Path video = config.path("video");
        FrameSourceFactory frames = video != null ? VideoFileSource.factory(video, !config.flag("video.fast"), Clock.SYSTEM)
                : Cameras.factory(config.camera(), Clock.SYSTEM);
        Optional<Calibration.Observation> result;
        try (HandDetector detector = Detectors.create(config.string("vision.detector"))) {
            result = new Calibrator(detector, Clock.SYSTEM, System.out, steadyFrames, 1_000).run(frames,
                    seconds * 1_000);
        }
        if (result.isEmpty()) {
            return 1;
        }
        if (save) {
            Map<String, String> updates = new LinkedHashMap<>(source.cameraOptionsGiven());
            updates.putAll(Calibrator.settings(result.get()));
            Path backup = ConfigFileEdit.rewrite(file, updates);
            System.out.println("calibrate: saved " + String.join(", ", updates.keySet()) + " to " + file
                    + " (the file as it was: " + backup + ")");
        }
        return 0;
    }
}
