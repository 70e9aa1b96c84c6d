// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.EnumSet;
import java.util.Set;
import org.glovearm.protocol.net.Role;

/**
 * Who may do what, as one table of verb × role (Moquette's {@code Authorizator} in spirit):
 * each verb lists the roles allowed it and the refusal every other role gets. {@code ping},
 * {@code status} and {@code bye} are every admitted client's and are not listed.
 */
enum Permissions {
    PUBLISH("only a source publishes; a controller uses 'send ARM (x,y,z)'", Role.SOURCE),
    FOLLOW("only an arm follows a source", Role.ARM),
    SEND("only a controller commands an arm directly", Role.CONTROLLER),
    STOP("only a controller stops an arm", Role.CONTROLLER),
    RESUME("only a controller resumes an arm", Role.CONTROLLER),
    RECORD("only a controller records", Role.CONTROLLER),
    REPLAY("only a controller replays", Role.CONTROLLER),
    LIST_RECORDINGS("recordings are listed to observers and controllers", Role.OBSERVER, Role.CONTROLLER);

    private final String refusal;
    private final Set<Role> allowed;

    Permissions(String refusal, Role first, Role... rest) {
        this.refusal = refusal;
        this.allowed = EnumSet.of(first, rest);
    }

    boolean allows(Role role) {
        return allowed.contains(role);
    }

    /** The detail of the {@code error:14} a role not allowed this verb is answered with. */
    String refusal() {
        return refusal;
    }
}
