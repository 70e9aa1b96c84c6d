// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

/** The transport under a session (a TCP connection today, a WebSocket later), as the hub sees it. */
public interface Peer {
    /** Sends {@code lastLine} after what is queued, then closes; cuts the link if it does not drain in time. */
    void closeAfter(String lastLine);

    /** Where the client connects from, for logs. */
    String remoteAddress();
}
