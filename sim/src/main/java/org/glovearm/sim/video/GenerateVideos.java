// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** Writes the synthetic glove videos and their ground truth: {@code <name>.avi} and {@code <name>.truth.csv}. */
@Command(name = "generate-videos", mixinStandardHelpOptions = true, versionProvider = GenerateVideos.Version.class,
        description = "Render the synthetic glove videos with ground truth (deterministic, seeded).")
public final class GenerateVideos implements Callable<Integer> {
    @Option(names = "--out", defaultValue = "test-videos", description = "Output folder (default: ${DEFAULT-VALUE}).")
    private Path out;

    @Option(names = "--only", description = "Render only the video of this name.")
    private String only;

    @Option(names = "--frames", description = "Override the number of frames (e.g. a long soak video).")
    private Integer frames;

    public static void main(String[] args) {
        System.exit(new CommandLine(new GenerateVideos()).execute(args));
    }

    @Override
    public Integer call() throws IOException {
        Files.createDirectories(out);
        List<SceneSpec> specs = only == null ? VideoSet.committed() : List.of(VideoSet.named(only));
        for (SceneSpec spec : specs) {
            SceneSpec s = frames == null ? spec : spec.withFrames(frames);
            Path avi = write(s, out);
            System.out.printf("%-28s %5d frames %4dx%-4d %8d bytes%n", s.name(), s.frames(), s.widthPx(),
                    s.heightPx(), Files.size(avi));
        }
        return 0;
    }

    /** Renders {@code spec} into {@code dir}; returns the video's path. */
    public static Path write(SceneSpec spec, Path dir) throws IOException {
        Path avi = dir.resolve(spec.name() + ".avi");
        SceneRenderer renderer = new SceneRenderer(spec);
        byte[] gray = new byte[spec.widthPx() * spec.heightPx()];
        try (MjpegAviWriter video = new MjpegAviWriter(avi, spec.widthPx(), spec.heightPx(), spec.fps(),
                spec.jpegQuality());
             TruthCsv truth = new TruthCsv(dir.resolve(spec.name() + ".truth.csv"))) {
            for (int k = 0; k < spec.frames(); k++) {
                truth.write(renderer.render(k, gray));
                video.write(gray);
            }
        }
        return avi;
    }

    /** The jar's version, the pom's, as every glovearm program reports it. */
    static final class Version implements picocli.CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {org.glovearm.protocol.console.Versions.of("generate-videos", GenerateVideos.class)};
        }
    }
}
