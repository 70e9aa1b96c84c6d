// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code doctor}: checks the set-up and says what is wrong in plain words; exit status 1 if anything failed. */
@Command(name = "doctor", mixinStandardHelpOptions = true,
        description = {"Check the set-up and say what is wrong, one plain line per check.",
            "Checks OpenCV's native library, the camera (or the --video file), the serial port and its"
                + " permissions, the firmware's banner, the server and its token; with --follow, those of a"
                + " remote arm."})
final class DoctorCommand implements Callable<Integer> {
    @Mixin
    SourceOptions source;

    @Mixin
    RunOptions run;

    @Option(names = "--follow", description = "Check the set-up of `follow` instead (a remote arm: no camera; the"
            + " server's arm token, follow.name and follow.source).")
    boolean follow;

    @Option(names = "--source", paramLabel = "NAME", description = "With --follow: the glove client it follows, as"
            + " for follow. [follow.source, default glove]")
    String followSource;

    @Override
    public Integer call() throws Exception {
        ClientConfig config = run.apply(source.resolve());
        if (follow) {
            config.override("follow.name", run.links.name) // --name is the arm's name, as for follow
                    .override("follow.source", followSource);
        }
        config.validate();
        List<Doctor.Finding> report = new Doctor(Doctor.Timeouts.DEFAULT).examine(config, follow);
        report.forEach(f -> System.out.println(f.line()));
        boolean healthy = Doctor.healthy(report);
        System.out.println(healthy ? "doctor: nothing failed" : "doctor: fix the FAIL lines above, then run doctor again");
        return healthy ? 0 : 1;
    }
}
