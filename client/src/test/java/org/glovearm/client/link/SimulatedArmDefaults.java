// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.util.List;
import org.glovearm.sim.arm.SimulatedArm;

/** The factory settings as a {@code $$} listing prints them, from the twin's copy of defaults.h. */
final class SimulatedArmDefaults {
    private SimulatedArmDefaults() {
    }

    static List<String> listing() {
        return SimulatedArm.defaults().entrySet().stream().map(e -> "$" + e.getKey() + "=" + e.getValue()).toList();
    }
}
