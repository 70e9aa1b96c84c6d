// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The command line: {@link org.glovearm.server.cli.ServerMain} reads the options (picocli), builds
 * the configuration, starts the server and the web app, and stops them on a signal.
 *
 * <p>May use every other server package; nothing uses it.
 */
package org.glovearm.server.cli;
