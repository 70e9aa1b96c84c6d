package org.glovearm.client.app;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.glovearm.client.capture.FrameSource;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.control.LinearArmController;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.client.vision.OpenCv;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * The glove client: frames in, {@code (x,y,z)} out to the serial arm and the server. Prints the
 * command stream as it goes and a summary at the end.
 */
@Command(name = "glovearm-client", mixinStandardHelpOptions = true, version = "glovearm client 0.1.0",
        description = "Track the IR glove in a video and drive the arm with (x,y,z) commands.")
public final class ClientMain implements Callable<Integer> {
    @Option(names = "--video", required = true, description = "Recorded glove video to replay.")
    Path video;

    @Option(names = "--fast", description = "Replay as fast as possible instead of at the video's frame rate.")
    boolean fast;

    @Option(names = "--serial", description = "Serial device of the arm's board (e.g. /dev/ttyACM0 or a pty).")
    String serialPath;

    @Option(names = "--baud", defaultValue = "9600", description = "Serial speed, bps (default: ${DEFAULT-VALUE}).")
    int baud;

    @Option(names = "--server", description = "The glovearm server, HOST:PORT, to publish the commands to.")
    String server;

    @Option(names = "--name", defaultValue = "glove", description = "This client's name on the server (default: ${DEFAULT-VALUE}).")
    String name;

    @Option(names = "--token", description = "The server's source token (printed once by the server at first start).")
    String token;

    @Option(names = "--trace", description = "Write one CSV row per frame to this file.")
    Path trace;

    @Option(names = "--figures", description = "Folder for the paper's Fig. 2 and Fig. 3 of one frame.")
    Path figures;

    @Option(names = "--figure-frame", defaultValue = "30", description = "Frame drawn in the figures (default: ${DEFAULT-VALUE}).")
    long figureFrame;

    @Option(names = "--detector", defaultValue = Detectors.DEFAULT,
            description = "Vision pipeline: robust or paper (the paper's literal stages) (default: ${DEFAULT-VALUE}).")
    String detectorName;

    @Option(names = "--quiet", description = "Do not print each command.")
    boolean quiet;

    private final Map<String, ArmLink> links = new LinkedHashMap<>();

    public static void main(String[] args) {
        System.exit(new CommandLine(new ClientMain()).execute(args));
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        OpenCv.load();
        if (serialPath != null) {
            links.put("serial " + serialPath, SerialArmLink.open(serialPath, baud));
        }
        if (server != null) {
            int colon = server.lastIndexOf(':');
            if (colon < 1) {
                throw new CommandLine.ParameterException(new CommandLine(this), "--server wants HOST:PORT, got " + server);
            }
            links.put("server " + server, ServerLink.connect(server.substring(0, colon),
                    Integer.parseInt(server.substring(colon + 1)), name, token));
        }
        RunSummary summary = new RunSummary();
        try (FrameSource source = new VideoFileSource(video);
             HandDetector detector = Detectors.create(detectorName);
             FigureWriter figureWriter = new FigureWriter();
             TraceWriter traceWriter = trace == null ? null : new TraceWriter(trace)) {
            ClientPipeline pipeline = new ClientPipeline(detector,
                    new LinearArmController(LinearArmController.DEFAULT_DEG_PER_NORM), new ArrayList<>(links.values()));
            System.out.printf("client: %s, %dx%d at %.1f fps, %d frames%n", video, source.widthPx(),
                    source.heightPx(), source.fps(), source.frameCount());
            VideoReplay.run(source, pipeline, !fast, (gray, r) -> {
                summary.add(r);
                figureWriter.track(r);
                if (traceWriter != null) {
                    traceWriter.write(r);
                }
                if (figures != null && r.frame() == figureFrame) {
                    for (Path p : figureWriter.write(figures, gray, pipeline.lastBinary(), r)) {
                        System.out.println("client: wrote " + p);
                    }
                }
                if (!quiet) {
                    System.out.printf("frame %4d %-7s %s%n", r.frame(), r.detection().status().word(),
                            r.command() == null ? "hold" : r.command());
                }
            });
        } finally {
            drainAndClose();
        }
        System.out.println("client: " + summary);
        return 0;
    }

    /** Gives each link a moment to deliver its last command, then prints its counters. */
    private void drainAndClose() throws InterruptedException {
        long deadlineNs = System.nanoTime() + 2_000_000_000L;
        for (Map.Entry<String, ArmLink> e : links.entrySet()) {
            ArmLink link = e.getValue();
            while (System.nanoTime() < deadlineNs && !link.isIdle()) {
                Thread.sleep(10);
            }
            link.close();
            LinkStats s = link.stats();
            System.out.printf("client: %s: submitted %d, sent %d, acknowledged %d, rejected %d, superseded %d,"
                    + " timeouts %d, reconnects %d%n", e.getKey(), s.submitted(), s.sent(), s.acknowledged(),
                    s.rejected(), s.superseded(), s.timeouts(), s.reconnects());
        }
    }


}
