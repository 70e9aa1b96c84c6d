// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.List;
import java.util.Optional;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.client.vision.ReferenceTracker;
import org.glovearm.client.vision.RollAndGrip;
import org.glovearm.client.vision.RollGripTracker;
import org.glovearm.protocol.ArmCommand;
import org.opencv.core.Mat;

/**
 * The stages of one frame through the paper's chain: detect the glove, take its displacement from
 * the reference, let the controller turn it into angles, hand the command to every link. Owns no
 * thread and no camera. The one thing that runs a frame through them is {@link ClientStateMachine},
 * a state per stage (Fig. 9), in runs and tests alike; {@link WarmUp} calls the same stages, without
 * links, to compile them before the first frame.
 */
public final class ClientPipeline {
    private final HandDetector detector;
    private final ArmController controller;
    private final List<ArmLink> links;
    private final int servos;
    private final ReferenceTracker reference = new ReferenceTracker();
    /** Roll and grip, measured only for five servos (the wrist and the claw follow them). */
    private final RollGripTracker poses;
    /** The roll and grip {@link #measure} found in the frame being processed, for {@link #result}. */
    private RollAndGrip lastPose = RollAndGrip.UNKNOWN;
    private long frames;

    /** The paper's pipeline: every command is the three-angle line {@code (x,y,z)}. */
    public ClientPipeline(HandDetector detector, ArmController controller, List<ArmLink> links) {
        this(detector, controller, links, ArmServos.PAPER);
    }

    /** Five servos and no link: the wrist and the claw follow the hand (benchmarks, tests). */
    public static ClientPipeline fiveServos(HandDetector detector, ArmController controller) {
        return new ClientPipeline(detector, controller, List.of(), ArmServos.ALL);
    }

    /** @param servos 3, the paper's {@code (x,y,z)}, or 5, {@code (x,y,z,w,g)} ({@link ArmServos#toSend}) */
    public ClientPipeline(HandDetector detector, ArmController controller, List<ArmLink> links, int servos) {
        if (servos != ArmServos.PAPER && servos != ArmServos.ALL) {
            throw new IllegalArgumentException("servos is 3 or 5, not " + servos);
        }
        this.detector = detector;
        this.controller = controller;
        this.links = List.copyOf(links);
        this.servos = servos;
        this.poses = servos == ArmServos.ALL ? new RollGripTracker() : null;
    }

    /** Stage 1: finds the glove in the frame. */
    public HandDetection detect(Mat gray) {
        return detector.detect(gray);
    }

    /**
     * Stage 2: the hand centre's displacement from the reference, normalised by the frame height;
     * the first seen hand becomes the reference (displacement zero).
     */
    public HandSample measure(HandDetection d, int heightPx, long tMs) {
        lastPose = poses == null ? RollAndGrip.UNKNOWN : poses.measure(d);
        if (d.status() == TrackingStatus.LOST) {
            return HandSample.lost(tMs);
        }
        double[] delta = reference.displacement(d.cxPx(), d.cyPx(), d.z());
        return new HandSample(tMs, d.status(), delta[0] / heightPx, delta[1] / heightPx, delta[2] / heightPx,
                lastPose.rollDeg(), lastPose.grip());
    }

    /**
     * Stage 3: the controller's command for this sample as the line for the arm's servos, empty
     * when the arm should hold.
     */
    public Optional<ArmCommand> control(HandSample sample) {
        return controller.update(sample).map(c -> ArmServos.toSend(c, servos));
    }

    /** Stage 4: hands the command to every link; returns at once (links never block). */
    public void send(ArmCommand command) {
        links.forEach(link -> link.submit(command));
    }

    /** Numbers the frame and bundles what was made of it. */
    public FrameResult result(long tMs, HandDetection d, ArmCommand commandOrNull) {
        FrameResult r = new FrameResult(frames++, tMs, d, commandOrNull, lastPose);
        lastPose = RollAndGrip.UNKNOWN;
        return r;
    }

    /** True once a reference hand centre is held. */
    public boolean hasReference() {
        return reference.hasReference();
    }

    /** Takes the reference again at the next frame that sees the hand. */
    public void recentre() {
        reference.recentre();
        if (poses != null) {
            poses.recentre();
        }
        controller.recentre();
    }

    /** The binary image of the last frame (Fig. 2). */
    public Mat lastBinary() {
        return detector.lastBinary();
    }
}
