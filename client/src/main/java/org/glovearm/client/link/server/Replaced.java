// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import java.io.IOException;

/**
 * The server gave this client's name to a newer connection and closed this one ({@code error:13}
 * in mid-session). The server replaces a connection of the same name and role so that a client
 * coming back after a half-open connection is not locked out; that old connection is dead, so
 * its client never reads the kick. A client that does read it is alive: another live client runs
 * under the same name: a passing one ({@code doctor}'s hello), after which the client comes back,
 * or a lasting one (two follow Pis left at the default name), which a second replacement at once
 * shows and against which the client stays off rather than the two taking turns for ever.
 */
final class Replaced extends IOException {
    Replaced(String serverLine) {
        super(serverLine);
    }
}
