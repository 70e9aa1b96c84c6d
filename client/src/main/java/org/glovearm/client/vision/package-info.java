// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The paper's image stages, each a unit, and the two detectors that compose them (docs/vision.md):
 * {@link org.glovearm.client.vision.RangeStretch}, {@link org.glovearm.client.vision.BrightPass},
 * {@link org.glovearm.client.vision.CircleSearch} (Hough) and
 * {@link org.glovearm.client.vision.BlobSearch} (bright regions, {@link org.glovearm.client.vision.Blob}),
 * {@link org.glovearm.client.vision.SubPixelCentre}, {@link org.glovearm.client.vision.FiveCircleChooser}
 * and {@link org.glovearm.client.vision.HandChooser} (with {@link org.glovearm.client.vision.Similarity}),
 * {@link org.glovearm.client.vision.HandGeometry}, {@link org.glovearm.client.vision.ReferenceTracker},
 * {@link org.glovearm.client.vision.RollGripTracker} (roll and grip, {@link org.glovearm.client.vision.RollAndGrip},
 * fingers named by {@link org.glovearm.client.vision.FingerNaming});
 * {@link org.glovearm.client.vision.PaperDetector} (literal) and
 * {@link org.glovearm.client.vision.RobustDetector} (default) behind
 * {@link org.glovearm.client.vision.HandDetector}, chosen by name in
 * {@link org.glovearm.client.vision.Detectors}; results are {@link org.glovearm.client.vision.HandDetection}
 * and {@link org.glovearm.client.vision.LedSpot}. No I/O, no clock. May import the JDK, OpenCV
 * (core, imgproc), {@code base} and {@code opencv}.
 */
package org.glovearm.client.vision;
