// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The server's logic, independent of any transport and of the disk:
 * {@link org.glovearm.server.hub.ClientProtocol} (a client's lines: hello first, deadlines),
 * {@link org.glovearm.server.hub.Hub} (a thin dispatcher), {@code Registry} (names, admission),
 * {@code Router} (where commands go), {@code Permissions} (role × verb),
 * {@link org.glovearm.server.hub.Session}, {@link org.glovearm.server.hub.Outbox} and
 * {@code StrikeBucket}. Time comes from the injected clock in
 * {@link org.glovearm.server.hub.HubConfig}; nothing here blocks on a client or a file.
 *
 * <p>May use {@code recording} (the desk, which does the I/O on its own thread) and {@code auth}.
 */
package org.glovearm.server.hub;
