package org.glovearm.client.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;

/**
 * The controller driving the simulated arm (the firmware's pure-Java twin) through the real wire
 * format: every command it emits is encoded as the serial line, parsed and answered by the arm.
 */
class FuzzyArmControllerSimulatedArmTest {
    private long nowMs;
    private final SimulatedArm arm = new SimulatedArm(() -> nowMs);
    private final ByteArrayOutputStream replies = new ByteArrayOutputStream();
    private final FuzzyArmController controller = FuzzyArmController.withDefaults();
    private int lines;

    private void run(Trajectory trajectory, Noise noise, long seed, int fromFrame) throws IOException {
        SyntheticHand hand = new SyntheticHand(trajectory, noise, seed);
        for (int k = 0; k < trajectory.frames(); k++) {
            nowMs = SyntheticHand.tMs(fromFrame + k);
            HandSample sample = new HandSample(nowMs, TrackingStatus.OK, hand.measuredXNorm(k), -hand.measuredXNorm(k), 0);
            var command = controller.update(sample);
            if (command.isPresent()) {
                byte[] line = ArmCommandCodec.encodeLine(command.get());
                arm.receive(line, 0, line.length, replies);
                lines++;
            }
        }
    }

    @Test
    void everyCommandIsAcceptedAndTheArmFollowsTheHandInRampedSteps() throws IOException {
        int frame = 0;
        for (Trajectory trajectory : Trajectory.values()) {
            run(trajectory, Noise.TYPICAL, 3, frame);
            frame += trajectory.frames();
        }
        assertEquals(0, arm.errors());
        String answered = replies.toString(StandardCharsets.US_ASCII);
        assertEquals(lines, answered.split("\n", -1).length - 1);
        assertTrue(answered.lines().allMatch("ok"::equals), answered);
        List<SimulatedArm.Received> received = arm.received();
        assertEquals(ArmCommand.CENTRE, received.get(0).command());
        for (int i = 1; i < received.size(); i++) {
            ArmCommand a = received.get(i - 1).command();
            ArmCommand b = received.get(i).command();
            int step = Math.max(Math.abs(a.xDeg() - b.xDeg()), Math.abs(a.yDeg() - b.yDeg()));
            assertTrue(step <= 11, "step of " + step + " deg at " + received.get(i).tMs() + " ms");
        }
        // The last trajectory is the 1 Hz sine on the right of the frame and mirrored upwards (dy =
        // -dx): base and shoulder both above the middle, and equal, since the default rules are
        // mirror images on the two axes.
        ArmCommand last = arm.pose();
        assertTrue(last.xDeg() > 100 && last.xDeg() == last.yDeg(), "pose " + last);
    }

    @Test
    void theLinkStaysQuietWhileTheHandRests() throws IOException {
        run(Trajectory.REST, Noise.TYPICAL, 4, 0);
        int settled = arm.received().size();
        long lastSentMs = arm.received().get(settled - 1).tMs();
        run(Trajectory.REST, Noise.TYPICAL, 5, Trajectory.REST.frames());
        assertTrue(lastSentMs < 1000, "the arm settled within a second, last line at " + lastSentMs + " ms");
        assertEquals(settled, arm.received().size(), "lines sent in the second rest period");
    }
}
