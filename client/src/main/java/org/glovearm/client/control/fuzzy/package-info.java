// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The project's own Mamdani fuzzy engine and its rule-file reader: {@link
 * org.glovearm.client.control.fuzzy.Fcl} turns IEC 61131-7 FCL text into a {@link
 * org.glovearm.client.control.fuzzy.FuzzySystem} (piecewise-linear sets, min/max, clip
 * implication, max aggregation, exact centroid, explicit "no rule fired"). Pure logic on the JDK
 * alone; the only I/O is {@code Fcl.load(Path)} and the classpath read of the shipped default.
 * Checked against scikit-fuzzy by golden tables (tools/fuzzy, docs/fuzzy.md).
 */
package org.glovearm.client.control.fuzzy;
