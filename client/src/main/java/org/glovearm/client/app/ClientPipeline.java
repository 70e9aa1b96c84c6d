package org.glovearm.client.app;

import java.util.List;
import java.util.Optional;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.control.TrackingStatus;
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

    /** Processes one grey frame captured at {@code tMs}. */
    public FrameResult process(Mat gray, long tMs) {
        HandDetection d = detector.detect(gray);
        HandSample sample;
        if (d.status() == TrackingStatus.LOST) {
            sample = HandSample.lost(tMs);
        } else {
            double[] delta = reference.displacement(d.cxPx(), d.cyPx(), d.z());
            double heightPx = gray.rows();
            sample = new HandSample(tMs, d.status(), delta[0] / heightPx, delta[1] / heightPx, delta[2] / heightPx);
        }
        Optional<ArmCommand> command = controller.update(sample);
        command.ifPresent(c -> links.forEach(link -> link.submit(c)));
        return new FrameResult(frames++, tMs, d, command.orElse(null));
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
