// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * One bright spot taken for a glove LED: its centre in pixels (centre of pixel (col, row) at
 * (col, row), x to the right, y downwards) and its radius in pixels.
 */
public record LedSpot(double xPx, double yPx, double radiusPx) {
}
