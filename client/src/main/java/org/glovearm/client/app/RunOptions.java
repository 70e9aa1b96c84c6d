package org.glovearm.client.app;

import java.nio.file.Path;
import picocli.CommandLine.Option;

/** The options of {@code run}: outputs and pictures. Left out, each keeps the config's value. */
public final class RunOptions {
    @Option(names = "--serial", paramLabel = "PORT", description = "Serial device of the arm's board (/dev/ttyACM0, or a pty). [serial.port]")
    String serialPath;

    @Option(names = "--baud", description = "Serial speed, bps. [serial.baud, default 9600]")
    Integer baud;

    @Option(names = "--server", paramLabel = "HOST:PORT", description = "The glovearm server to publish the commands to. [server.host, server.port]")
    String server;

    @Option(names = "--name", description = "This client's name on the server. [server.name, default glove]")
    String name;

    @Option(names = "--token", description = "The server's source token (in the server's tokens.properties). [server.token]")
    String token;

    @Option(names = "--rules", paramLabel = "FILE", description = "Fuzzy rules in IEC 61131-7 FCL replacing the built-in default.fcl (docs/fuzzy.md). [control.rules]")
    Path rules;

    @Option(names = "--trace", paramLabel = "FILE", description = "Write one CSV row per frame, with latencies. [trace]")
    Path trace;

    @Option(names = "--preview", negatable = true, description = "Show Fig. 2 and Fig. 3 live in a window (needs a display). [preview, default false]")
    Boolean preview;

    @Option(names = "--record-preview", paramLabel = "FILE", description = "Record Fig. 2 and Fig. 3 side by side to an MJPEG AVI, also headless. [preview.record]")
    Path recordPreview;

    @Option(names = "--figures", paramLabel = "DIR", description = "Write the paper's Fig. 2 and Fig. 3 of one frame into this folder.")
    Path figures;

    @Option(names = "--figure-frame", defaultValue = "30", description = "Frame drawn by --figures (default: ${DEFAULT-VALUE}).")
    long figureFrame;

    @Option(names = "--realtime-priority", paramLabel = "N", description = "Run the capture thread under SCHED_RR at priority N (1..99; needs root or LimitRTPRIO); 0 keeps normal priority. [realtime.priority, default 0]")
    Integer realtimePriority;

    @Option(names = "--warmup-frames", paramLabel = "N", description = "Synthetic frames run through a throwaway detector and controller before the first real one, so the first seconds are not run by the interpreter; 0 for none. [warmup.frames, default 300]")
    Integer warmupFrames;

    @Option(names = "--quiet", description = "Do not print each command (a replay then shows a progress bar on stderr).")
    boolean quiet;

    /** These options over {@code c}. */
    ClientConfig apply(ClientConfig c) {
        c.override("serial.port", serialPath).override("serial.baud", baud).override("server.name", name)
                .override("server.token", token).override("trace", trace).override("preview", preview)
                .override("preview.record", recordPreview).override("control.rules", rules)
                .override("realtime.priority", realtimePriority).override("warmup.frames", warmupFrames);
        if (server != null) {
            int colon = server.lastIndexOf(':');
            if (colon < 1 || colon == server.length() - 1) {
                throw new IllegalArgumentException("--server wants HOST:PORT, got " + server);
            }
            c.override("server.host", server.substring(0, colon)).override("server.port", server.substring(colon + 1));
        }
        return c;
    }
}
