// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The program, above every other client package: the command line ({@link
 * org.glovearm.client.app.ClientMain} with {@code run}, {@code follow}, {@code calibrate},
 * {@code doctor}), the settings ({@link org.glovearm.client.app.ClientConfig}), the paper's Fig. 9
 * state machine ({@link org.glovearm.client.app.ClientStateMachine}, the one loop that runs a
 * frame through {@link org.glovearm.client.app.ClientPipeline}'s stages), the runs that wire
 * sources, detector, controller and links ({@link org.glovearm.client.app.ClientRun},
 * {@link org.glovearm.client.app.FollowRun}), warm-up, calibration, doctor, traces, latencies,
 * figures, preview and the real-time priority. May import every client package, common-protocol,
 * common-cli, picocli, SLF4J, OpenCV and Swing.
 */
package org.glovearm.client.app;
