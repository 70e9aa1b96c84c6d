// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The small vocabulary every other client package may share, and nothing else: time as the
 * loops see it ({@link org.glovearm.client.base.Clock}, injected wherever a loop paces, waits or
 * stamps), the one retry policy of links and camera ({@link org.glovearm.client.base.Backoff},
 * {@link org.glovearm.client.base.Outage}, {@link org.glovearm.client.base.Retry}) and the
 * links' connect / serve / back off loop ({@link org.glovearm.client.base.ReconnectLoop}), and
 * {@link org.glovearm.client.base.TrackingStatus}, how well a frame saw the glove (vision makes
 * it, control and app read it). May import the JDK only.
 */
package org.glovearm.client.base;
