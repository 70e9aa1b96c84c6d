package org.glovearm.client.app;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.capture.Cameras;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.FrameSourceFactory;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.CartesianMapping;
import org.glovearm.client.control.WristClawController;
import org.glovearm.client.control.ControllerTuning;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.fuzzy.Fcl;
import org.glovearm.client.control.fuzzy.FclException;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SerialPortOpener;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;

/**
 * The {@code run} command: builds the links, the frame source and the pipeline from the config,
 * drives the {@link ClientStateMachine} until the recording ends or the process is stopped
 * (SIGTERM from systemd included: the last command is then drained to the links), and prints the
 * command stream, the latencies and a summary.
 */
final class ClientRun {
    /** Frames a trace row waits for its links to write (a link writes on its own thread). */
    private static final int LATENCY_LAG_FRAMES = 3;

    private final ClientConfig config;
    private final RunOptions options;
    private final PrintStream out;
    private final PrintStream err;
    private final Clock clock = Clock.SYSTEM;
    private final Map<String, ArmLink> links = new LinkedHashMap<>();
    private final LatencyRecorder latency = new LatencyRecorder(clock);
    private final int warmUpFrames;
    /** 3 or 5: the line every link is sent (arm.servos). */
    private final int servos;
    /** Set by the shutdown hook (SIGTERM): the machine is asked to stop as soon as it exists. */
    private volatile boolean stopping;
    private volatile ClientStateMachine running;

    ClientRun(ClientConfig config, RunOptions options, PrintStream out, PrintStream err) {
        this.config = config.validate();
        this.options = options;
        this.out = out;
        this.err = err;
        this.warmUpFrames = config.integer("warmup.frames");
        this.servos = config.servos();
    }

    /**
     * Everything the config can get wrong (the source, the rule file, the detector's name, the
     * links' settings) is read and refused before the first link opens: opening a serial port
     * resets an Arduino-class board.
     */
    int execute() throws IOException, InterruptedException {
        OpenCv.load();
        Path video = config.path("video");
        FrameSourceFactory sources = video != null
                ? VideoFileSource.factory(video, !config.flag("video.fast"), clock)
                : Cameras.factory(config.camera(), clock);
        SourceInfo info = video != null ? SourceInfo.of(video) : SourceInfo.of(config.camera());
        ArmController controller = controller();
        ServerEndpoint endpoint = serverEndpoint();
        int priority = realtimePriority();
        try (HandDetector detector = Detectors.create(config.string("vision.detector"))) {
            return execute(sources, info, controller, detector, endpoint, priority);
        }
    }

    private int execute(FrameSourceFactory sources, SourceInfo info, ArmController controller, HandDetector detector,
            ServerEndpoint endpoint, int priority) throws IOException, InterruptedException {
        try (GracefulStop onSigterm = GracefulStop.install(this::requestStop, config.isSet("serial.port"))) {
            try {
                openLinks(endpoint, priority);
                return runAndReport(sources, info, controller, detector, priority);
            } finally {
                closeLinks(); // those a failed run left open; a finished run has closed them
            }
        }
    }

    /** From the shutdown hook: the machine stops at its next step, or as soon as it exists. */
    private void requestStop() {
        stopping = true;
        ClientStateMachine m = running;
        if (m != null) {
            m.requestStop();
        }
    }

    private int runAndReport(FrameSourceFactory sources, SourceInfo info, ArmController controller,
            HandDetector detector, int priority) throws IOException, InterruptedException {
        boolean video = config.path("video") != null;
        double fps = info.fps();
        long totalFrames = info.frames();
        warmUp(info.widthPx(), info.heightPx());
        RunSummary summary = new RunSummary();
        Path tracePath = config.path("trace");
        List<String> linkNames = new ArrayList<>(links.keySet());
        boolean ok;
        List<String> unreached = List.of();
        try (FigureWriter figureWriter = new FigureWriter();
             TraceWriter trace = tracePath == null ? null : new TraceWriter(tracePath, LatencyLog.columns(linkNames),
                     servos == ArmServos.ALL);
             Preview preview = new Preview(config.flag("preview"), config.path("preview.record"), fps, figureWriter)) {
            ClientPipeline pipeline = new ClientPipeline(detector, controller, new ArrayList<>(links.values()), servos);
            LatencyLog latencyLog = new LatencyLog(latency, linkNames, trace, LATENCY_LAG_FRAMES);
            ProgressBar progress = video && options.quiet ? new ProgressBar(err, totalFrames, 200) : null;
            ClientStateMachine machine = new ClientStateMachine(sources, pipeline, clock, new Backoff(200, 5_000),
                    (from, to, why) -> { }, (gray, r, t) -> {
                        summary.add(r);
                        figureWriter.track(r);
                        latencyLog.add(r, t);
                        if (options.figures != null && r.frame() == options.figureFrame) {
                            for (Path p : figureWriter.write(options.figures, gray, pipeline.lastBinary(), r)) {
                                out.println("client: wrote " + p);
                            }
                        }
                        if (preview.enabled()) { // the binary image is built for the preview alone
                            preview.show(gray, pipeline.lastBinary(), r);
                        }
                        if (progress != null) {
                            progress.frameDone(clock.nowNs());
                        }
                        if (!options.quiet) {
                            out.printf("frame %4d %-7s %s%n", r.frame(), r.detection().status().word(),
                                    r.command() == null ? "hold" : r.command());
                        }
                    });
            running = machine;
            if (stopping) {
                machine.requestStop();
            }
            raiseCapturePriority(priority);
            try {
                ok = machine.run();
                if (progress != null) {
                    progress.finish(clock.nowNs());
                }
            } finally {
                unreached = drainAndClose();
            }
            latencyLog.finish();
            if (!ok) {
                err.println("client: " + machine.failure());
            }
            latencyLog.summary().forEach(l -> out.println("client: " + l));
        }
        out.println("client: " + summary);
        // A replay into a mistyped port or a refused token must not end as a success.
        unreached.forEach(name -> err.println("client: nothing reached the " + name
                + " link: it never got through (its warnings above say why)"));
        return ok && unreached.isEmpty() ? 0 : 1;
    }

    /**
     * The configured real-time priority, or 0: none asked, or a replay as fast as possible, which
     * never sleeps, so under SCHED_RR it would hold a core.
     */
    private int realtimePriority() {
        int priority = config.integer("realtime.priority");
        if (priority != 0) {
            RealtimePriority.requireInRange(priority);
        }
        boolean fastReplay = config.path("video") != null && config.flag("video.fast");
        return fastReplay ? 0 : priority;
    }

    /**
     * The state machine runs on this thread: it gets the configured real-time priority, as do the
     * serial link's threads (see {@link #openLinks}); other threads keep normal priority.
     */
    private void raiseCapturePriority(int priority) {
        if (priority == 0) {
            if (config.integer("realtime.priority") != 0) {
                err.println("client: capture thread at normal priority: a replay as fast as possible is no real-time job");
            }
            return;
        }
        String refused = RealtimePriority.applyToCurrentThread(priority);
        if (refused == null) {
            err.println("client: capture thread at real-time priority " + priority + " (SCHED_RR)");
        } else {
            err.println("client: capture thread at normal priority: " + refused);
        }
    }

    /** A source's frame rate, frame count (-1 for a camera) and frame size, known before it runs. */
    private record SourceInfo(double fps, long frames, int widthPx, int heightPx) {
        static SourceInfo of(Path video) throws IOException {
            try (VideoFileSource s = new VideoFileSource(video)) {
                return new SourceInfo(s.fps(), s.frameCount(), s.widthPx(), s.heightPx());
            }
        }

        static SourceInfo of(CameraSettings camera) {
            return new SourceInfo(camera.fps(), -1, camera.widthPx(), camera.heightPx());
        }
    }

    /**
     * Runs the configured number of synthetic frames through a detector and a controller of the
     * configured kinds (then thrown away), so that the first real frames find the per-frame code
     * compiled ({@link WarmUp}).
     */
    private void warmUp(int widthPx, int heightPx) throws IOException {
        if (warmUpFrames == 0 || widthPx <= 0 || heightPx <= 0) {
            return;
        }
        try (HandDetector detector = Detectors.create(config.string("vision.detector"))) {
            WarmUp.Result r = WarmUp.run(detector, controller(), servos, widthPx, heightPx, warmUpFrames, clock);
            err.printf("client: warmed up on %d synthetic %dx%d frames in %d ms (the glove found in %d)%n",
                    r.frames(), widthPx, heightPx, r.elapsedNs() / 1_000_000, r.handFrames());
        }
    }

    /** The server link's endpoint as configured, null for none; checked before any link opens. */
    private ServerEndpoint serverEndpoint() {
        if (!config.isSet("server.host")) {
            return null;
        }
        String token = config.isSet("server.token") ? config.string("server.token") : null;
        return ServerEndpoint.plain(config.string("server.host"), config.integer("server.port"),
                config.string("server.name"), token).withWrites(latency.serverWrites("server"));
    }

    private void openLinks(ServerEndpoint endpoint, int priority) {
        if (config.isSet("serial.port")) {
            String port = config.string("serial.port");
            // The link's threads share the capture thread's priority; the capture thread reports
            // whether the kernel granted it, so a refusal here is not repeated.
            Runnable threadSetup = priority == 0 ? () -> { } : () -> RealtimePriority.applyToCurrentThread(priority);
            links.put("serial", new SerialArmLink(latency.wrap("serial",
                    new SerialPortOpener(port, config.integer("serial.baud"))), SerialArmLink.Timing.DEFAULT,
                    threadSetup));
        }
        if (endpoint != null) {
            links.put("server", new ServerLink(endpoint, ClientTiming.DEFAULT));
        }
    }

    private void closeLinks() {
        links.values().forEach(ArmLink::close);
        links.clear();
    }

    /**
     * Gives each link a moment to deliver its last command, then prints its counters; returns the
     * links that were given commands and sent none.
     */
    private List<String> drainAndClose() throws InterruptedException {
        List<String> unreached = new ArrayList<>();
        long deadlineNs = clock.nowNs() + TimeUnit.MILLISECONDS.toNanos(GracefulStop.DRAIN_MS);
        for (Map.Entry<String, ArmLink> e : links.entrySet()) {
            ArmLink link = e.getValue();
            link.awaitIdle(clock, deadlineNs);
            link.close();
            LinkStats s = link.stats();
            out.println("client: " + e.getKey() + ": " + s.summary());
            if (s.submitted() > 0 && s.sent() == 0) {
                unreached.add(e.getKey());
            }
        }
        links.clear();
        return unreached;
    }

    /**
     * The controller of docs/fuzzy.md: the paper's per-joint rules (the user's rule file when one
     * is configured), or the claw's Cartesian map (docs/cartesian.md); for five servos, the wrist
     * and the claw from the hand's roll and grip on top.
     */
    private ArmController controller() throws IOException {
        ArmController joints = jointController();
        return servos == ArmServos.ALL ? WristClawController.withDefaults(joints) : joints;
    }

    private ArmController jointController() throws IOException {
        Path rules = config.path("control.rules");
        if (config.string("control.mapping").equals("cartesian")) {
            if (rules != null) {
                throw new IllegalArgumentException("config control.rules (from " + config.origin("control.rules")
                        + ") sets the joint mapping's rules; control.mapping = cartesian (from "
                        + config.origin("control.mapping") + ") has none: leave one of them out");
            }
            return FuzzyArmController.cartesian(CartesianMapping.markTwo(), ControllerTuning.defaults());
        }
        if (rules == null) {
            return FuzzyArmController.withDefaults();
        }
        try {
            return new FuzzyArmController(Fcl.load(rules), ControllerTuning.defaults());
        } catch (FclException e) {
            throw new IOException("rule file " + e.getMessage(), e);
        }
    }
}
