// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import java.util.Locale;

/**
 * What a client of the server is allowed to do; chosen in the handshake and fixed for the
 * connection. Each role has its own token (docs/protocol.md, "TCP (server)").
 */
public enum Role {
    /** A glove client: publishes its {@code (x,y,z)} stream under its own name. */
    SOURCE,
    /** Drives a real or simulated arm; receives the stream of the source it follows. */
    ARM,
    /** Read-only: a monitor or a phone; receives every source's stream. */
    OBSERVER,
    /** May command an arm directly, record and replay. */
    CONTROLLER;

    /** The lower-case name used on the wire, e.g. {@code source}. */
    public String wireName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Reads a wire name; {@code null} when the text names no role. */
    public static Role ofWireName(String text) {
        for (Role role : values()) {
            if (role.wireName().equals(text)) {
                return role;
            }
        }
        return null;
    }
}
