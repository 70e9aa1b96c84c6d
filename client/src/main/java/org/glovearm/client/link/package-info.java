// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Where commands leave the client: the {@link org.glovearm.client.link.ArmLink} contract (never
 * blocks; latest value wins; {@link org.glovearm.client.link.LinkStats}), and the serial arm:
 * {@link org.glovearm.client.link.SerialArmLink}, a thin shell of threads and device around the
 * pure {@link org.glovearm.client.link.SerialStreamer} (character-counting window, FIFO,
 * latest-value slot, stop state), its {@link org.glovearm.client.link.Resync} and
 * {@link org.glovearm.client.link.SerialCounters}; the device behind
 * {@link org.glovearm.client.link.DeviceConnection}, opened by
 * {@link org.glovearm.client.link.SerialPortOpener} (jSerialComm);
 * {@link org.glovearm.client.link.LatestValue}, the one-slot mailbox. The board's lines are read
 * as common-protocol's {@code BoardReply}. May import the JDK, {@code base}, common-protocol,
 * SLF4J and jSerialComm; the server link lives in {@code link.server}.
 */
package org.glovearm.client.link;
