// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.SyntheticHand.Noise;
import org.glovearm.client.control.SyntheticHand.Trajectory;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;

/**
 * The controller driving the simulated arm (the firmware's pure-Java twin, command timeout
 * included) through the real wire format. The driver here does what the client's link side must:
 * send each command the controller emits, and while the controller is quiet re-send the last one
 * every 250 ms, half the firmware's 1 s command timeout.
 */
class FuzzyArmControllerSimulatedArmTest {
    private static final long HOLD_PERIOD_MS = 250;

    private long nowMs;
    private final SimulatedArm arm = new SimulatedArm(() -> nowMs);
    private final ByteArrayOutputStream replies = new ByteArrayOutputStream();
    private final FuzzyArmController controller = FuzzyArmController.withDefaults();
    private ArmCommand lastSent;
    private long lastLineMs;
    private int lines;

    private void run(Trajectory trajectory, long seed, int fromFrame, boolean resendWhileQuiet) throws IOException {
        SyntheticHand hand = new SyntheticHand(trajectory, Noise.TYPICAL, seed);
        for (int k = 0; k < trajectory.frames(); k++) {
            nowMs = SyntheticHand.tMs(fromFrame + k);
            arm.advance(replies);
            double xNorm = hand.measuredXNorm(k);
            var command = controller.update(new HandSample(nowMs, TrackingStatus.OK, xNorm, -xNorm, 0));
            if (command.isPresent()) {
                send(command.get());
            } else if (resendWhileQuiet && lastSent != null && nowMs - lastLineMs >= HOLD_PERIOD_MS) {
                send(lastSent);
            }
        }
    }

    private void send(ArmCommand command) throws IOException {
        byte[] line = ArmCommandCodec.encodeLine(command);
        arm.receive(line, 0, line.length, replies);
        lastSent = command;
        lastLineMs = nowMs;
        lines++;
    }

    private String answered() {
        return replies.toString(StandardCharsets.US_ASCII);
    }

    @Test
    void everyCommandIsAcceptedAndTheArmFollowsTheHandInRampedSteps() throws IOException {
        int frame = 0;
        for (Trajectory trajectory : Trajectory.values()) {
            run(trajectory, 3, frame, true);
            frame += trajectory.frames();
        }
        assertEquals(0, arm.errors());
        assertEquals(SimulatedArm.State.RUN, arm.state());
        assertEquals(lines, answered().lines().count(), answered());
        assertTrue(answered().lines().allMatch("ok"::equals), answered());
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
    void aRestingHandChangesNothingAndTheReSendsKeepTheBoardFromTimingOut() throws IOException {
        run(Trajectory.REST, 4, 0, true);
        ArmCommand settled = arm.pose();
        int frames = Trajectory.REST.frames();
        run(Trajectory.REST, 5, frames, true);
        run(Trajectory.REST, 6, 2 * frames, true);
        List<SimulatedArm.Received> later = arm.received().stream()
                .filter(r -> r.tMs() >= SyntheticHand.tMs(frames)).toList();
        assertTrue(later.size() >= 25, "re-sends in 8 s: " + later.size());
        for (int i = 1; i < later.size(); i++) {
            long gapMs = later.get(i).tMs() - later.get(i - 1).tMs();
            assertTrue(gapMs <= HOLD_PERIOD_MS + 34, "a gap of " + gapMs + " ms between lines");
        }
        assertTrue(later.stream().allMatch(r -> r.command().equals(settled)), "the pose never changed: " + later);
        assertEquals(SimulatedArm.State.RUN, arm.state());
    }

    @Test
    void withoutReSendsTheBoardTakesTheQuietForALostLink() throws IOException {
        // Why the link side must re-send: the controller is silent while the hand rests.
        run(Trajectory.REST, 7, 0, false);
        run(Trajectory.REST, 8, Trajectory.REST.frames(), false);
        assertEquals(SimulatedArm.State.TIMEOUT, arm.state());
        assertTrue(answered().contains("[MSG:timeout"), answered());
    }
}
