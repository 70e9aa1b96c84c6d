// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.List;
import org.glovearm.client.opencv.OpenCv;

/** The one place a detector is chosen by name: {@code robust} (the default) or {@code paper}. */
public final class Detectors {
    public static final String ROBUST = "robust";
    public static final String PAPER = "paper";
    public static final String DEFAULT = ROBUST;
    public static final List<String> NAMES = List.of(ROBUST, PAPER);

    private Detectors() {
    }

    /**
     * A new detector of that name (loads OpenCV first).
     *
     * @throws IllegalArgumentException for an unknown name, listing the known ones
     */
    public static HandDetector create(String name) {
        OpenCv.load();
        switch (name) {
            case ROBUST:
                return new RobustDetector();
            case PAPER:
                return new PaperDetector();
            default:
                throw new IllegalArgumentException("unknown detector '" + name + "': choose one of " + NAMES);
        }
    }
}
