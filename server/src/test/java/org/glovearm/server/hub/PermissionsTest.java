// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.EnumSet;
import java.util.Map;
import java.util.Set;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;

/** The role × verb table, cell by cell, as docs/protocol.md states who may do what. */
class PermissionsTest {
    private static final Map<Permissions, Set<Role>> EXPECTED = Map.of(
            Permissions.PUBLISH, EnumSet.of(Role.SOURCE),
            Permissions.FOLLOW, EnumSet.of(Role.ARM),
            Permissions.SEND, EnumSet.of(Role.CONTROLLER),
            Permissions.STOP, EnumSet.of(Role.CONTROLLER),
            Permissions.RESUME, EnumSet.of(Role.CONTROLLER),
            Permissions.RECORD, EnumSet.of(Role.CONTROLLER),
            Permissions.REPLAY, EnumSet.of(Role.CONTROLLER),
            Permissions.LIST_RECORDINGS, EnumSet.of(Role.OBSERVER, Role.CONTROLLER));

    @Test
    void everyVerbIsAllowedExactlyTheRolesTheProtocolGivesIt() {
        assertEquals(EnumSet.allOf(Permissions.class), EnumSet.copyOf(EXPECTED.keySet()), "every verb has a row");
        for (Permissions verb : Permissions.values()) {
            for (Role role : Role.values()) {
                assertEquals(EXPECTED.get(verb).contains(role), verb.allows(role), verb + " for " + role);
            }
        }
    }
}
