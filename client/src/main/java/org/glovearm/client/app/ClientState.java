// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

/**
 * The states of the client program, after the paper's Fig. 9. One frame normally goes
 * CAPTURE, PROCESS, FUZZY, SEND and back to CAPTURE; FUZZY goes straight back to CAPTURE when the
 * arm should hold. Docs: docs/architecture.md, "Client application".
 */
public enum ClientState {
    /** Nothing opened yet. */
    START,
    /** Opening the frame source (camera or recording); the links connect on their own threads. */
    CONNECT,
    /** Waiting for a frame with all five LEDs: its hand centre becomes the reference (zero). */
    TAKE_REFERENCE,
    /** Reading the next frame. */
    CAPTURE,
    /** Finding the glove and measuring the hand centre's displacement from the reference. */
    PROCESS,
    /** Turning the displacement into servo angles. */
    FUZZY,
    /** Handing the angles to every link (never blocks). */
    SEND,
    /** The source failed: it is closed, the arm holds, and CONNECT is retried after a back-off. */
    ERROR,
    /** Finished: end of a recording, a stop request, or a failure that retrying cannot mend. */
    STOPPED
}
