// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.base;

/** How well a frame saw the glove; written to the trace as {@code ok}, {@code partial}, {@code lost}. */
public enum TrackingStatus {
    /** All five LEDs found. */
    OK,
    /** Some LEDs missing; the hand centre is an estimate (see docs/vision.md for the policy). */
    PARTIAL,
    /** No hand in this frame: the arm must hold. */
    LOST;

    /** The word used in traces and logs. */
    public String word() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}
