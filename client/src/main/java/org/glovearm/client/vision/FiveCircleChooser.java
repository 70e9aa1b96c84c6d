// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * The paper's choice among the circles found: the five "of most approximate diameter". Sorted by
 * radius, the window of five consecutive circles with the smallest radius spread wins; with five
 * or fewer circles all are kept. Pure logic.
 */
public final class FiveCircleChooser {
    public static final int LEDS = 5;

    private FiveCircleChooser() {
    }

    public static List<LedSpot> choose(List<LedSpot> circles) {
        if (circles.size() <= LEDS) {
            return List.copyOf(circles);
        }
        List<LedSpot> byRadius = new ArrayList<>(circles);
        byRadius.sort(Comparator.comparingDouble(LedSpot::radiusPx));
        int best = 0;
        double bestSpread = Double.POSITIVE_INFINITY;
        for (int i = 0; i + LEDS <= byRadius.size(); i++) {
            double spread = byRadius.get(i + LEDS - 1).radiusPx() - byRadius.get(i).radiusPx();
            if (spread < bestSpread) {
                bestSpread = spread;
                best = i;
            }
        }
        return List.copyOf(byRadius.subList(best, best + LEDS));
    }
}
