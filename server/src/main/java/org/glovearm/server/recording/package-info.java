// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Recordings and replays: {@link org.glovearm.server.recording.RecordingDesk} does every read
 * and write of a recording on its own thread behind a bounded queue, over a
 * {@link org.glovearm.server.recording.RecordingStore} ({@link org.glovearm.server.recording.FileRecordingStore}
 * on disk); {@link org.glovearm.server.recording.Replayer} plays one back to an arm at its
 * recorded timing.
 *
 * <p>Uses no other server package (only the common protocol's command type and codec).
 */
package org.glovearm.server.recording;
