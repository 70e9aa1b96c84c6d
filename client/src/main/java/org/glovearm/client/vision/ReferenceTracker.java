// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * The paper's last stage: the first hand centre seen becomes the reference, and every later
 * centre is reported as a displacement from it. {@link #recentre()} makes the next seen centre the
 * new reference. Pure state, no I/O.
 */
public final class ReferenceTracker {
    private double refXPx = Double.NaN;
    private double refYPx = Double.NaN;
    private double refZ = Double.NaN;

    /** True once a reference is held. */
    public boolean hasReference() {
        return !Double.isNaN(refXPx);
    }

    /** Forgets the reference; the next {@link #displacement} call takes a new one. */
    public void recentre() {
        refXPx = Double.NaN;
        refYPx = Double.NaN;
        refZ = Double.NaN;
    }

    /**
     * Displacement of a seen hand from the reference, taking the reference first if none is held.
     *
     * @return {dxPx, dyPx, dz}
     */
    public double[] displacement(double cxPx, double cyPx, double z) {
        if (!hasReference()) {
            refXPx = cxPx;
            refYPx = cyPx;
            refZ = z;
        }
        return new double[] {cxPx - refXPx, cyPx - refYPx, z - refZ};
    }
}
