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
import org.glovearm.client.capture.Clock;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.control.LinearArmController;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerFeed;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.client.vision.OpenCv;
import org.glovearm.client.vision.Detectors;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.Tokens;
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
     * Allowed difference, degrees. The default detector's hand centre is within 1 px of the truth
     * (docs/vision.md); at 180 degrees per frame height (480 px) that is 0.4 degree, and rounding
     * to whole degrees adds up to 1 between the two sides.
     */
    private static final int TOLERANCE_XY_DEG = 1;
    private static final int TOLERANCE_Z_DEG = 1;
    private static final String VIDEO = "circle_640x480_stray";

    @TempDir
    Path dir;

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    @Test
    void theArmReceivesTheAnglesTheTruthImplies() throws Exception {
        List<FrameTruth> truth = TruthCsv.read(TestVideos.truth(VIDEO));
        LinearArmController controller = new LinearArmController(LinearArmController.DEFAULT_DEG_PER_NORM);
        SimulatedArmTwin device = new SimulatedArmTwin();
        SimulatedArmTwin remoteDevice = new SimulatedArmTwin();
        Tokens tokens = Tokens.generate(new SecureRandom());
        List<ArmCommand> expected = new ArrayList<>();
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
            long[] frames = {0};
            // The client's own run loop (the paper's Fig. 9 state machine), on the recording as
            // fast as it decodes.
            ClientStateMachine client = new ClientStateMachine(
                    VideoFileSource.factory(TestVideos.video(VIDEO), false, Clock.SYSTEM), pipeline, Clock.SYSTEM,
                    new Backoff(10, 100), (from, to, why) -> { }, (gray, r, frameTiming) -> {
                        frames[0]++;
                        if (r.command() == null) {
                            return; // the reference frame: nothing is sent
                        }
                        FrameTruth t = truth.get((int) r.frame());
                        double h = gray.rows();
                        expected.add(controller.angles((t.handCxPx() - t0.handCxPx()) / h,
                                (t.handCyPx() - t0.handCyPx()) / h, (t.z() - t0.z()) / h));
                        // Wait for each command to be answered before the next frame, so
                        // latest-value-wins never drops one and commands pair up with frames.
                        awaitSettled(serial, expected.size());
                        awaitSettled(remoteSerial, expected.size());
                    });
            assertTrue(client.run(), client.failure());
            assertEquals(truth.size(), frames[0]);
            assertEquals(truth.size() - 1, expected.size(), "a command on every frame but the reference");
        }
        assertMatchesTruth(expected, device.arm());
        assertMatchesTruth(expected, remoteDevice.arm());
    }

    private static void assertMatchesTruth(List<ArmCommand> expected, SimulatedArm arm) {
        List<SimulatedArm.Received> received = arm.received();
        assertEquals(expected.size(), received.size(), "one command per frame");
        assertEquals(0, arm.errors());
        int worstXy = 0;
        int worstZ = 0;
        for (int k = 0; k < expected.size(); k++) {
            ArmCommand want = expected.get(k);
            ArmCommand got = received.get(k).command();
            worstXy = Math.max(worstXy, Math.max(Math.abs(want.xDeg() - got.xDeg()), Math.abs(want.yDeg() - got.yDeg())));
            worstZ = Math.max(worstZ, Math.abs(want.zDeg() - got.zDeg()));
        }
        assertTrue(worstXy <= TOLERANCE_XY_DEG, "x/y off by up to " + worstXy + " deg");
        assertTrue(worstZ <= TOLERANCE_Z_DEG, "z off by up to " + worstZ + " deg");
        // The motion is real: the circle sweeps the base and shoulder over tens of degrees, and
        // the stray reflection in this video never pulled a command off the hand.
        int minX = received.stream().mapToInt(r -> r.command().xDeg()).min().orElseThrow();
        int maxX = received.stream().mapToInt(r -> r.command().xDeg()).max().orElseThrow();
        assertTrue(maxX - minX > 40, "base swept only " + (maxX - minX) + " deg");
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

    private static void awaitSettled(ArmLink link, long commands) throws java.io.IOException {
        long deadline = System.nanoTime() + 5_000_000_000L;
        while (true) {
            LinkStats s = link.stats();
            if (s.acknowledged() + s.rejected() + s.timeouts() >= commands) {
                return;
            }
            if (System.nanoTime() > deadline) {
                throw new java.io.IOException("link did not settle: " + s);
            }
            Thread.onSpinWait();
        }
    }
}
