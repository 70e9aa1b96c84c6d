// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.client.vision.LedSpot;
import org.opencv.core.Mat;

/** A detector that returns the detections it was given, in order, then "lost". Counts its calls. */
public final class ScriptedDetector implements HandDetector {
    private final Deque<HandDetection> script = new ArrayDeque<>();
    private final Mat binary = new Mat();
    private int calls;

    public ScriptedDetector then(HandDetection d) {
        script.add(d);
        return this;
    }

    /** Five LEDs on a small circle around the given centre. */
    public static HandDetection hand(double cxPx, double cyPx) {
        List<LedSpot> leds = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            double a = 2 * Math.PI * i / 5;
            leds.add(new LedSpot(cxPx + 20 * Math.cos(a), cyPx + 20 * Math.sin(a), 3));
        }
        return HandDetection.of(TrackingStatus.OK, leds);
    }

    public int calls() {
        return calls;
    }

    @Override
    public HandDetection detect(Mat gray) {
        calls++;
        HandDetection d = script.poll();
        return d == null ? HandDetection.lost() : d;
    }

    @Override
    public Mat lastBinary() {
        return binary;
    }

    @Override
    public void close() {
        binary.release();
    }
}
