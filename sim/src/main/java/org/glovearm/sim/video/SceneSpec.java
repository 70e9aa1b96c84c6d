// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

/**
 * Everything that makes one synthetic glove video: the motion, the camera and the scene's faults.
 * Intensities are in digital numbers (DN, 0..255) before the camera clips them.
 *
 * @param name              file stem, e.g. {@code circle_640x480}
 * @param trajectory        the hand's motion
 * @param widthPx           frame width
 * @param heightPx          frame height
 * @param fps               frame rate (frames are {@code 1/fps} apart)
 * @param frames            number of frames
 * @param seed              seed of every random choice: the same spec gives the same bytes
 * @param noiseSigmaDn      camera noise, Gaussian, per pixel
 * @param ambientDn         mean level of ambient light
 * @param gradientDn        extra ambient light across the frame, left (0) to right (this value)
 * @param flickerFraction   amplitude of the ambient lights' 100 Hz flicker, seen through the shutter
 * @param exposureFraction  part of the frame period the shutter is open; &gt; 0 renders motion blur
 * @param straySpot         adds a bright round reflection that is not a glove LED
 * @param occludedLed       index of a LED hidden by the hand for the middle third of the video, or -1
 * @param ledRadiusOfHeight LED radius as a fraction of frame height at rest span
 * @param jpegQuality       MJPEG quality 0..1
 */
public record SceneSpec(String name, Trajectory trajectory, int widthPx, int heightPx, int fps, int frames,
        long seed, double noiseSigmaDn, double ambientDn, double gradientDn, double flickerFraction,
        double exposureFraction, boolean straySpot, int occludedLed, double ledRadiusOfHeight,
        float jpegQuality) {

    /** A clean indoor scene: mild noise and light, no faults. Change what a video needs with the withers. */
    public static SceneSpec of(String name, Trajectory trajectory, int widthPx, int heightPx, int frames, long seed) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, 30, frames, seed, 2.0, 25, 0, 0, 0,
                false, -1, 0.0095, 0.75f);
    }

    public SceneSpec withNoise(double sigmaDn) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, sigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, straySpot, occludedLed, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withAmbient(double levelDn, double gradient, double flicker) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, levelDn,
                gradient, flicker, exposureFraction, straySpot, occludedLed, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withBlur(double exposure) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposure, straySpot, occludedLed, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withStraySpot() {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, true, occludedLed, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withOccludedLed(int led) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, straySpot, led, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withFrames(int count) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, count, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, straySpot, occludedLed, ledRadiusOfHeight, jpegQuality);
    }

    public SceneSpec withLedRadius(double radiusOfHeight) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, straySpot, occludedLed, radiusOfHeight, jpegQuality);
    }

    public SceneSpec withJpegQuality(float quality) {
        return new SceneSpec(name, trajectory, widthPx, heightPx, fps, frames, seed, noiseSigmaDn, ambientDn,
                gradientDn, flickerFraction, exposureFraction, straySpot, occludedLed, ledRadiusOfHeight, quality);
    }

    /** True when LED {@code led} is hidden in frame {@code frame}. */
    public boolean hidden(int led, int frame) {
        return led == occludedLed && frame >= frames / 3 && frame < 2 * frames / 3;
    }
}
