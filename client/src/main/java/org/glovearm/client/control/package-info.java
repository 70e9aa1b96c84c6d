// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * From hand measurement to servo command, frame by frame: the {@link
 * org.glovearm.client.control.ArmController} contract the pipeline calls, its inputs ({@link
 * org.glovearm.client.control.HandSample}), and the controllers: {@link
 * org.glovearm.client.control.FuzzyArmController} (fuzzy rules from {@code fuzzy}, wrapped in a
 * tremor filter, rate limit, hysteresis quantiser, hold and ramped re-centre, its {@link
 * org.glovearm.client.control.JointMap} per-axis or {@link org.glovearm.client.control.CartesianMapping}
 * on {@link org.glovearm.client.control.TwoLinkIk}), and for five servos {@link
 * org.glovearm.client.control.WristClawController} with {@link org.glovearm.client.control.ClawHysteresis}. Pure logic: no
 * camera, no serial port, no clock; time comes in with each sample. May import the JDK,
 * {@code base}, {@code control.fuzzy} and common-protocol.
 */
package org.glovearm.client.control;
