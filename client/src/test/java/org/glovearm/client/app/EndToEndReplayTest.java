package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.TestVideos;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.FuzzyArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerFeed;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.glovearm.sim.arm.SimulatedArm;
import org.glovearm.sim.video.FrameTruth;
import org.glovearm.sim.video.TruthCsv;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole chain on a committed video: frames are decoded, the glove found, angles computed and
 * sent two ways, as in the paper: over the serial protocol to the local arm, and through the real
 * server (in-process, on loopback) to a remote arm that follows this glove and drives its own
 * simulated board. The angles both arms receive must be those the ground truth implies, frame by
 * frame.
 */
class EndToEndReplayTest {
    /**
     * Allowed difference between the arm's pose and the pose the truth implies, degrees. The
     * default detector's hand centre is within 0.1 px of the truth (docs/vision.md); through the
     * controller that is a few hundredths of a degree, but the 1-degree hysteresis quantiser may
     * then step on one frame earlier or later than it does for the truth.
     */
    private static final int TOLERANCE_DEG = 1;
    private static final String VIDEO = "circle_640x480_stray";

    /**
     * The shipped rules (default.fcl) read off by hand where exactly one set of an input fires
     * fully, so the output is that one triangle's centre: dx <= -0.4 only farLeft (base hardLeft,
     * 0 deg); dx = -0.2 only left (45); |dx| <= 0.03 only centre (90); and the mirror images.
     * Between two such points the two neighbouring sets share the firing and the centroid lies
     * between their centres. The shoulder's table is the same with dy's sign turned (a hand
     * raised, dy < 0, raises it). {input, angle} pairs, input rising.
     */
    private static final double[][] BASE_TABLE = {{-0.4, 0}, {-0.2, 45}, {-0.03, 90}, {0.03, 90}, {0.2, 135}, {0.4, 180}};
    private static final double[][] SHOULDER_TABLE = {{-0.4, 180}, {-0.2, 135}, {-0.03, 90}, {0.03, 90}, {0.2, 45}, {0.4, 0}};
    /**
     * How far behind the hand the arm may be, frames: the tremor FIR delays a ramp by 0.6 frames
     * and the One Euro stage, opened by the motion, adds about as much; the hand here moves the
     * base at most 2 deg a frame, well under the rate limit (10 deg a frame), which never binds.
     */
    private static final int LAG_FRAMES = 4;

    @TempDir
    Path dir;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    @Test
    void theArmReceivesTheAnglesTheTruthImplies() throws Exception {
        List<FrameTruth> truth = TruthCsv.read(TestVideos.truth(VIDEO));
        // The controller the client runs, and its twin fed the ground truth instead of the video.
        ArmController controller = FuzzyArmController.withDefaults();
        ArmController truthTwin = FuzzyArmController.withDefaults();
        SimulatedArmTwin device = new SimulatedArmTwin();
        SimulatedArmTwin remoteDevice = new SimulatedArmTwin();
        Tokens tokens = Tokens.generate(new SecureRandom());
        List<ArmCommand[]> poses = new ArrayList<>(); // per frame: {expected, local arm, remote arm}
        List<double[]> motion = new ArrayList<>(); // per frame: the truth's {dxNorm, dyNorm}
        SerialArmLink.Timing timing = new SerialArmLink.Timing(1_000, 10, 100);
        ClientTiming netTiming = new ClientTiming(2_000, 20, 200);
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).port(0).tokens(tokens)
                     .announce(new PrintStream(OutputStream.nullOutputStream())).build());
             SerialArmLink remoteSerial = new SerialArmLink(remoteDevice, timing);
             ServerFeed remoteArm = ServerFeed.arm(ServerEndpoint.plain("127.0.0.1", server.port(), "arm-2",
                     tokens.of(Role.ARM)), "glove-1", remoteSerial, netTiming);
             HandDetector detector = Detectors.create(Detectors.DEFAULT);
             SerialArmLink serial = new SerialArmLink(device, timing);
             ServerLink toServer = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-1",
                     tokens.of(Role.SOURCE)), netTiming)) {
            awaitConnected(toServer, remoteArm);
            ClientPipeline pipeline = new ClientPipeline(detector, controller, List.of(serial, toServer));
            FrameTruth t0 = truth.get(0);
            ArmCommand[] expected = {null};
            long[] frames = {0};
            // The client's own run loop (the paper's Fig. 9 state machine), on the recording as
            // fast as it decodes.
            ClientStateMachine client = new ClientStateMachine(
                    VideoFileSource.factory(TestVideos.video(VIDEO), false, Clock.SYSTEM), pipeline, Clock.SYSTEM,
                    new Backoff(10, 100), (from, to, why) -> { }, (gray, r, frameTiming) -> {
                        frames[0]++;
                        if (r.frame() == 0) {
                            return; // the reference frame: nothing is sent, the twin starts next frame
                        }
                        FrameTruth t = truth.get((int) r.frame());
                        double h = gray.rows();
                        truthTwin.update(new HandSample(r.tMs(), TrackingStatus.OK, (t.handCxPx() - t0.handCxPx()) / h,
                                (t.handCyPx() - t0.handCyPx()) / h, (t.z() - t0.z()) / h)).ifPresent(c -> expected[0] = c);
                        if (r.command() != null) {
                            // Each command reaches both arms before the next frame, so
                            // latest-value-wins drops none and poses pair up with frames.
                            awaitPose(device, r.command());
                            awaitPose(remoteDevice, r.command());
                        }
                        poses.add(new ArmCommand[] {expected[0], device.arm().pose(), remoteDevice.arm().pose()});
                        motion.add(new double[] {(t.handCxPx() - t0.handCxPx()) / h, (t.handCyPx() - t0.handCyPx()) / h});
                    });
            assertTrue(client.run(), client.failure());
            assertEquals(truth.size(), frames[0]);
        }
        assertEquals(truth.size() - 1, poses.size());
        int worst = 0;
        for (ArmCommand[] p : poses) {
            assertEquals(p[0] == null, p[1] == null, "the arm moves from the first frame the truth moves it");
            if (p[0] != null) {
                worst = Math.max(worst, Math.max(differenceDeg(p[0], p[1]), differenceDeg(p[0], p[2])));
            }
        }
        assertTrue(worst <= TOLERANCE_DEG, "the arms were up to " + worst + " deg off the truth's pose");
        assertPosesFollowTheTable(poses, motion);
        for (SimulatedArm arm : List.of(device.arm(), remoteDevice.arm())) {
            assertEquals(0, arm.errors());
            // The motion is real: the circle sweeps the base over tens of degrees, and the stray
            // reflection in this video never pulled a command off the hand.
            int minX = arm.received().stream().mapToInt(r -> r.command().xDeg()).min().orElseThrow();
            int maxX = arm.received().stream().mapToInt(r -> r.command().xDeg()).max().orElseThrow();
            assertTrue(maxX - minX > 40, "base swept only " + (maxX - minX) + " deg");
        }
    }

    /**
     * The check that does not use the controller: each pose the arms hold lies within what the
     * hand-read table gives for where the truth's hand was over the last LAG_FRAMES frames. The
     * truth moves the hand 0.4 frame heights left, so the base must travel from 90 toward 0.
     */
    private static void assertPosesFollowTheTable(List<ArmCommand[]> poses, List<double[]> motion) {
        double[] worst = new double[2];
        for (int k = 0; k < poses.size(); k++) {
            if (poses.get(k)[1] == null) {
                continue;
            }
            double[] lo = {Double.MAX_VALUE, Double.MAX_VALUE};
            double[] hi = {-Double.MAX_VALUE, -Double.MAX_VALUE};
            for (int j = Math.max(0, k - LAG_FRAMES); j <= k; j++) {
                for (int axis = 0; axis < 2; axis++) {
                    double[] bounds = bracket(axis == 0 ? BASE_TABLE : SHOULDER_TABLE, motion.get(j)[axis]);
                    lo[axis] = Math.min(lo[axis], bounds[0]);
                    hi[axis] = Math.max(hi[axis], bounds[1]);
                }
            }
            for (ArmCommand pose : new ArmCommand[] {poses.get(k)[1], poses.get(k)[2]}) {
                int[] angles = {pose.xDeg(), pose.yDeg()};
                for (int axis = 0; axis < 2; axis++) {
                    double outside = Math.max(lo[axis] - angles[axis], angles[axis] - hi[axis]);
                    worst[axis] = Math.max(worst[axis], outside);
                    assertTrue(outside <= TOLERANCE_DEG, "frame " + (k + 1) + ": " + (axis == 0 ? "base " : "shoulder ")
                            + angles[axis] + " outside the table's " + lo[axis] + ".." + hi[axis]);
                }
                assertEquals(90, pose.zDeg(), TOLERANCE_DEG, "the truth's hand keeps its distance: z stays centred");
            }
        }
        ArmCommand last = poses.get(poses.size() - 1)[1];
        double lastDx = motion.get(motion.size() - 1)[0];
        assertTrue(lastDx < -0.35 && last.xDeg() < 20, "the hand ended at dx " + lastDx + ", the base at " + last.xDeg());
    }

    /** The least and the most the table allows at input x: the values at the points around it. */
    private static double[] bracket(double[][] table, double x) {
        if (x <= table[0][0]) {
            return new double[] {table[0][1], table[0][1]};
        }
        for (int i = 1; i < table.length; i++) {
            if (x <= table[i][0]) {
                return new double[] {Math.min(table[i - 1][1], table[i][1]), Math.max(table[i - 1][1], table[i][1])};
            }
        }
        double end = table[table.length - 1][1];
        return new double[] {end, end};
    }

    private static int differenceDeg(ArmCommand a, ArmCommand b) {
        return Math.max(Math.abs(a.xDeg() - b.xDeg()), Math.max(Math.abs(a.yDeg() - b.yDeg()),
                Math.abs(a.zDeg() - b.zDeg())));
    }

    private static void awaitPose(SimulatedArmTwin device, ArmCommand pose) throws java.io.IOException {
        long deadline = System.nanoTime() + 5_000_000_000L;
        while (!pose.equals(device.arm().pose())) {
            if (System.nanoTime() > deadline) {
                throw new java.io.IOException("the arm never reached " + pose + ", it holds " + device.arm().pose());
            }
            Thread.onSpinWait();
        }
    }

    /** Both ends are greeted by the server before the first frame, so no command goes to nobody. */
    private static void awaitConnected(ServerLink source, ServerFeed arm) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!(source.isConnected() && arm.isConnected())) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("client and arm did not connect to the server");
            }
            Thread.sleep(5);
        }
    }
}
