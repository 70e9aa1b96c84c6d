// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * The smoothing of one normalised input before the fuzzy map: the tremor FIR, then a One Euro
 * stage that adds smoothing only while the hand is still. Filtering the displacement (not the
 * angle) keeps the map's slope from amplifying the noise the filter must remove.
 */
final class AxisFilter {
    private final TremorFir fir;
    private final OneEuroFilter oneEuro;

    AxisFilter(ControllerTuning tuning) {
        this.fir = new TremorFir(tuning.firTaps(), tuning.firDelayFrames(), tuning.framePeriodMs(),
                tuning.tremorLowHz(), tuning.tremorHighHz(), tuning.tremorToSensorRatio());
        this.oneEuro = new OneEuroFilter(tuning.minCutoffHz(), tuning.betaHzPerNormPerS(), tuning.dCutoffHz());
    }

    double filter(double xNorm, double dtS) {
        return oneEuro.filter(fir.filter(xNorm), dtS);
    }

    void reset(double xNorm) {
        fir.reset(xNorm);
        oneEuro.reset(xNorm);
    }
}
