// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Loading OpenCV's JNI library once per process ({@link org.glovearm.client.opencv.OpenCv}), from
 * Debian's {@code libopencv-java}: shared by capture (video and camera) and vision, so neither
 * depends on the other for it. May import the JDK and OpenCV.
 */
package org.glovearm.client.opencv;
