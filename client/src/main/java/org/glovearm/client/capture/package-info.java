// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Where frames come from: the {@link org.glovearm.client.capture.FrameSource} contract and its
 * makers ({@link org.glovearm.client.capture.FrameSourceFactory}), recorded video
 * ({@link org.glovearm.client.capture.VideoFileSource}, paced to its frame rate by
 * {@link org.glovearm.client.capture.PacedSource}), the V4L2 webcam
 * ({@link org.glovearm.client.capture.WebcamSource} with its requested
 * {@link org.glovearm.client.capture.CameraSettings}, read back by
 * {@link org.glovearm.client.capture.CameraCheck}, its real rate measured by
 * {@link org.glovearm.client.capture.FrameRateMonitor}). May import the JDK, OpenCV (videoio),
 * SLF4J, {@code base} and {@code opencv}; never vision, control, link or app.
 */
package org.glovearm.client.capture;
