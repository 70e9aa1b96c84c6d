// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.console;

/** The version every glovearm program reports: its jar's Implementation-Version, the build's pom version. */
public final class Versions {
    private Versions() {
    }

    /** "glovearm NAME 0.1.0-SNAPSHOT", or "(development build)" when run from classes, not a jar. */
    public static String of(String name, Class<?> program) {
        String v = program.getPackage() == null ? null : program.getPackage().getImplementationVersion();
        return "glovearm " + name + " " + (v == null ? "(development build)" : v);
    }
}
