// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Who may connect as what: {@link org.glovearm.server.auth.Tokens} (one token per role,
 * compared in constant time) and {@link org.glovearm.server.auth.TokenStore} (the owner-only
 * token file in the data directory, made at first start).
 *
 * <p>Uses no other server package.
 */
package org.glovearm.server.auth;
