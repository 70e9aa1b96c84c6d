// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;

/**
 * The default detector: the paper's stages in the paper's order, made accurate and robust.
 * <ol>
 *   <li>{@link RangeStretch.Finder}: the darkest and brightest pixel of the searched area;</li>
 *   <li>{@link BrightPass}: the pixels that the stretch puts at or above {@link #LOW_DN}, computed
 *       on the raw frame in one sweep (the stretched image is never written);</li>
 *   <li>circle search by {@link BlobSearch} (the connected white regions, 8-connected), each
 *       centre refined to sub-pixel by {@link SubPixelCentre}, which also drops spots that do
 *       not stand out of their surroundings as a light source does;</li>
 *   <li>the five LEDs by {@link HandChooser} (size, compactness, consistency with the last pose,
 *       the missing-LED policy);</li>
 *   <li>the hand centre and z of Fig. 4 by {@link HandGeometry}.</li>
 * </ol>
 * When the last frame showed the hand, the search runs first in a window around where the hand
 * can be now (last position plus its last motion, widened by the hand's size); only LEDs that fit
 * the last pose are trusted there: five, or four when the fifth's estimated place lies well inside
 * the window (it was searched there and is hidden). Anything else (fewer LEDs, a poor fit, a hidden
 * LED near the window's edge, no last pose) falls back to a full-frame search in the same frame, so
 * a window never loses a hand nor invents one.
 */
public final class RobustDetector implements HandDetector {
    /**
     * Lower edge of the bright band, in stretched DN. Lower than the paper's 240 so an LED a
     * little dimmer than the brightest light in the frame (a smaller or blurred one, one seen at
     * an angle) still passes; high enough that ambient light (a gradient reaching ~60% of the
     * LEDs' level) does not.
     */
    public static final int LOW_DN = 200;
    /** Candidates kept per search: enough for the glove plus a few strays, bounded for time. */
    static final int MAX_CANDIDATES = 9;
    /** A window covering more than this part of the frame saves nothing: search it all. */
    private static final double MAX_WINDOW_FRACTION = 0.6;

    /**
     * The bright pass of a window and of the full frame, kept apart: one image for both would be
     * reallocated (a frame's worth of fresh pages to fault in) on every frame that falls back from
     * the window to a full search, the frames that already cost the most.
     */
    private final Mat windowBinary = new Mat();
    private final Mat frameBinary = new Mat();
    /** The one of the two that holds the last search. */
    private Mat binary = windowBinary;
    private final Mat fullBinary = new Mat();
    private final RangeStretch.Finder ranges = new RangeStretch.Finder();
    private final BlobSearch blobs = new BlobSearch();
    private final SubPixelCentre centres = new SubPixelCentre();
    private final HandChooser chooser = new HandChooser();
    private Rect lastSearch = new Rect();
    private int frameWidthPx;
    private int frameHeightPx;
    /** LED centres of the last frame with a hand (template order), or null. */
    private double[] lastX;
    private double[] lastY;
    private double velocityXPx;
    private double velocityYPx;

    @Override
    public HandDetection detect(Mat gray) {
        HandDetector.requireGray(gray);
        frameWidthPx = gray.cols();
        frameHeightPx = gray.rows();
        HandChooser.Choice choice = null;
        Rect window = predictedWindow();
        if (window != null) {
            List<LedSpot> inWindow = candidates(gray, window);
            choice = chooser.chooseByTemplate(inWindow);
            if (choice == null) {
                choice = hiddenInside(chooser.chooseFourByTemplate(inWindow), window);
            }
        }
        if (choice == null) {
            choice = chooser.choose(candidates(gray, new Rect(0, 0, frameWidthPx, frameHeightPx)));
        }
        return result(choice);
    }

    /**
     * A partial hand found in the window, if the missing LED's estimated place lies well inside
     * the window: the window was searched there and nothing LED-like was found, so the full frame
     * cannot add it either. Otherwise null (search the full frame).
     */
    private static HandChooser.Choice hiddenInside(HandChooser.Choice partial, Rect window) {
        if (partial == null) {
            return null;
        }
        double x = partial.ledsX()[partial.estimatedLed()];
        double y = partial.ledsY()[partial.estimatedLed()];
        double insetPx = 4;
        for (LedSpot s : partial.seen()) {
            insetPx = Math.max(insetPx, 3 * s.radiusPx());
        }
        boolean inside = x >= window.x + insetPx && x <= window.x + window.width - insetPx
                && y >= window.y + insetPx && y <= window.y + window.height - insetPx;
        return inside ? partial : null;
    }

    /** Stages 1-3 over {@code area} of the frame: the refined round bright spots in it. */
    private List<LedSpot> candidates(Mat gray, Rect area) {
        lastSearch = area;
        Mat roi = gray.submat(area);
        try {
            RangeStretch.Range range = ranges.of(roi);
            binary = area.width == frameWidthPx && area.height == frameHeightPx ? frameBinary : windowBinary;
            BrightPass.applyRaw(roi, range, LOW_DN, binary);
            List<Blob> found = blobs.find(binary, area.x, area.y, MAX_CANDIDATES);
            List<LedSpot> spots = new ArrayList<>(found.size());
            for (Blob b : found) {
                LedSpot s = centres.refine(gray, b, halfGapPx(b, found));
                if (s != null) {
                    spots.add(s);
                }
            }
            return spots;
        } finally {
            roi.release();
        }
    }

    /**
     * Half the gap between {@code b}'s box and the nearest other box: the refinement window's
     * margin, so two close LEDs (big ones, or a small hand far away) never share pixels.
     */
    static int halfGapPx(Blob b, List<Blob> all) {
        int gap = Integer.MAX_VALUE;
        for (Blob o : all) {
            if (o == b) {
                continue;
            }
            int dx = Math.max(o.x0Px() - (b.x0Px() + b.widthPx()), b.x0Px() - (o.x0Px() + o.widthPx()));
            int dy = Math.max(o.y0Px() - (b.y0Px() + b.heightPx()), b.y0Px() - (o.y0Px() + o.heightPx()));
            gap = Math.min(gap, Math.max(dx, dy));
        }
        return gap == Integer.MAX_VALUE ? gap : Math.max(1, gap / 2);
    }

    private HandDetection result(HandChooser.Choice choice) {
        if (choice.status() == TrackingStatus.LOST) {
            lastX = null;
            return new HandDetection(TrackingStatus.LOST, choice.seen(), Double.NaN, Double.NaN, Double.NaN);
        }
        double[] lx = choice.ledsX();
        double[] ly = choice.ledsY();
        if (lastX != null) {
            velocityXPx = mean(lx) - mean(lastX);
            velocityYPx = mean(ly) - mean(lastY);
        } else {
            velocityXPx = 0;
            velocityYPx = 0;
        }
        lastX = lx.clone();
        lastY = ly.clone();
        double radiusPx = 0;
        for (LedSpot s : choice.seen()) {
            radiusPx += s.radiusPx() / choice.seen().size();
        }
        List<LedSpot> five = new ArrayList<>(HandChooser.LEDS);
        for (int led = 0; led < HandChooser.LEDS; led++) {
            five.add(new LedSpot(lx[led], ly[led], radiusPx));
        }
        HandGeometry.HandCentre c = HandGeometry.centreOf(five);
        return new HandDetection(choice.status(), choice.seen(), c.cxPx(), c.cyPx(), c.z());
    }

    /**
     * Where the hand can be in this frame: the last LED box moved by the last motion, widened by a
     * quarter of the hand's extent, the LEDs' size and the motion itself (an accelerating hand);
     * null when there is no last pose or the window would be most of the frame.
     */
    private Rect predictedWindow() {
        if (lastX == null || !chooser.hasTemplate()) {
            return null;
        }
        double minX = min(lastX) + velocityXPx;
        double maxX = max(lastX) + velocityXPx;
        double minY = min(lastY) + velocityYPx;
        double maxY = max(lastY) + velocityYPx;
        double extentPx = Math.max(maxX - minX, maxY - minY);
        double marginPx = 8 + 0.25 * extentPx + 0.5 * Math.hypot(velocityXPx, velocityYPx);
        int x0 = clamp((int) Math.floor(minX - marginPx), frameWidthPx);
        int y0 = clamp((int) Math.floor(minY - marginPx), frameHeightPx);
        int x1 = clamp((int) Math.ceil(maxX + marginPx) + 1, frameWidthPx);
        int y1 = clamp((int) Math.ceil(maxY + marginPx) + 1, frameHeightPx);
        if (x1 - x0 < 2 || y1 - y0 < 2
                || (x1 - x0) * (double) (y1 - y0) > MAX_WINDOW_FRACTION * frameWidthPx * frameHeightPx) {
            return null;
        }
        return new Rect(x0, y0, x1 - x0, y1 - y0);
    }

    /**
     * The binary image of the last search, drawn into a frame-sized image (black outside the
     * searched window), built on demand: the per-frame path never writes the whole frame.
     */
    @Override
    public Mat lastBinary() {
        fullBinary.create(frameHeightPx, frameWidthPx, CvType.CV_8U);
        fullBinary.setTo(new Scalar(0));
        if (!binary.empty() && lastSearch.width == binary.cols() && lastSearch.height == binary.rows()) {
            Mat target = fullBinary.submat(lastSearch);
            binary.copyTo(target);
            target.release();
        }
        return fullBinary;
    }

    @Override
    public void close() {
        windowBinary.release();
        frameBinary.release();
        fullBinary.release();
        blobs.close();
        ranges.close();
    }

    private static int clamp(int v, int limit) {
        return Math.max(0, Math.min(limit, v));
    }

    private static double mean(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s / v.length;
    }

    private static double min(double[] v) {
        double m = Double.POSITIVE_INFINITY;
        for (double x : v) {
            m = Math.min(m, x);
        }
        return m;
    }

    private static double max(double[] v) {
        double m = Double.NEGATIVE_INFINITY;
        for (double x : v) {
            m = Math.max(m, x);
        }
        return m;
    }
}
