package org.glovearm.client.app;

import java.util.List;
import java.util.Optional;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.client.vision.ReferenceTracker;
import org.glovearm.protocol.ArmCommand;
import org.opencv.core.Mat;

/**
 * One frame through the paper's chain: detect the glove, take its displacement from the reference,
 * let the controller turn it into angles, hand the command to every link. Owns no thread and no
 * camera: the caller supplies frames and their capture time, which makes replays deterministic.
 */
public final class ClientPipeline {
    private final HandDetector detector;
    private final ArmController controller;
    private final List<ArmLink> links;
    private final ReferenceTracker reference = new ReferenceTracker();
    private long frames;

    public ClientPipeline(HandDetector detector, ArmController controller, List<ArmLink> links) {
        this.detector = detector;
        this.controller = controller;
        this.links = List.copyOf(links);
    }

    /** Processes one grey frame captured at {@code tMs}: the four stages below in order. */
    public FrameResult process(Mat gray, long tMs) {
        HandDetection d = detect(gray);
        Optional<ArmCommand> command = control(measure(d, gray.rows(), tMs));
        command.ifPresent(this::send);
        return result(tMs, d, command.orElse(null));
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
        if (d.status() == TrackingStatus.LOST) {
            return HandSample.lost(tMs);
        }
        double[] delta = reference.displacement(d.cxPx(), d.cyPx(), d.z());
        return new HandSample(tMs, d.status(), delta[0] / heightPx, delta[1] / heightPx, delta[2] / heightPx);
    }

    /** Stage 3: the controller's command for this sample, empty when the arm should hold. */
    public Optional<ArmCommand> control(HandSample sample) {
        return controller.update(sample);
    }

    /** Stage 4: hands the command to every link; returns at once (links never block). */
    public void send(ArmCommand command) {
        links.forEach(link -> link.submit(command));
    }

    /** Numbers the frame and bundles what was made of it. */
    public FrameResult result(long tMs, HandDetection d, ArmCommand commandOrNull) {
        return new FrameResult(frames++, tMs, d, commandOrNull);
    }

    /** True once a reference hand centre is held. */
    public boolean hasReference() {
        return reference.hasReference();
    }

    /** Takes the reference again at the next frame that sees the hand. */
    public void recentre() {
        reference.recentre();
        controller.recentre();
    }

    /** The binary image of the last frame (Fig. 2). */
    public Mat lastBinary() {
        return detector.lastBinary();
    }
}
