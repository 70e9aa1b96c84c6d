// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.sim.video.GenerateVideos;
import org.glovearm.sim.video.SceneSpec;
import org.glovearm.sim.video.VideoSet;

/**
 * The accuracy command (scripts/vision-accuracy.sh): scores the default and the paper detector,
 * side by side, on the committed videos and on the extended set, which it generates into a
 * temporary folder first. Arguments: the committed video folder (default {@code test-videos}),
 * then optional {@code --no-extended}. Exit status 1 when the default detector misses a goal.
 */
public final class AccuracyMain {
    private AccuracyMain() {
    }

    public static void main(String[] args) throws IOException {
        OpenCv.load();
        Path committed = Path.of(args.length > 0 && !args[0].startsWith("--") ? args[0] : "test-videos");
        boolean extended = !List.of(args).contains("--no-extended");
        List<Path> videos = new ArrayList<>(avis(committed));
        Path tmp = null;
        if (extended) {
            tmp = Files.createTempDirectory("glovearm-accuracy");
            for (SceneSpec spec : VideoSet.extended()) {
                videos.add(GenerateVideos.write(spec, tmp));
            }
        }
        boolean allMet = true;
        System.out.println(Accuracy.Score.HEADER);
        try {
            for (Path avi : videos) {
                for (String name : List.of(Detectors.DEFAULT, Detectors.PAPER)) {
                    Accuracy.Score s = Accuracy.score(avi, name);
                    boolean met = s.meetsGoals();
                    System.out.println(s + (name.equals(Detectors.DEFAULT) && !met ? "  GOAL MISSED" : ""));
                    allMet &= met || !name.equals(Detectors.DEFAULT);
                }
            }
        } finally {
            if (tmp != null) {
                deleteTree(tmp);
            }
        }
        System.out.println(allMet ? "default detector: every goal met on every video"
                : "default detector: goals missed (see GOAL MISSED)");
        System.exit(allMet ? 0 : 1);
    }

    static List<Path> avis(Path dir) throws IOException {
        List<Path> out = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*.avi")) {
            ds.forEach(out::add);
        }
        out.sort(Comparator.naturalOrder());
        return out;
    }

    static void deleteTree(Path dir) throws IOException {
        try (var walk = Files.walk(dir)) {
            for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }
}
