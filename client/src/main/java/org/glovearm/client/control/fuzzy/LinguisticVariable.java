// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A named quantity with its universe (min..max) and its terms, in declaration order. Inputs are
 * clamped to the universe before fuzzification; for outputs the universe is the span the centroid
 * is integrated over.
 */
public final class LinguisticVariable {
    private final String name;
    private final double min;
    private final double max;
    private final List<String> termNames;
    private final List<MembershipFunction> terms;

    public LinguisticVariable(String name, double min, double max, Map<String, MembershipFunction> terms) {
        if (!Double.isFinite(min) || !Double.isFinite(max) || !(min < max)) {
            throw new IllegalArgumentException(name + ": universe " + min + " .. " + max + " must have min < max");
        }
        if (terms.isEmpty()) {
            throw new IllegalArgumentException(name + ": a variable needs at least one term");
        }
        LinkedHashMap<String, MembershipFunction> copy = new LinkedHashMap<>(terms);
        this.name = name;
        this.min = min;
        this.max = max;
        this.termNames = List.copyOf(copy.keySet());
        this.terms = List.copyOf(copy.values());
    }

    public String name() {
        return name;
    }

    public double min() {
        return min;
    }

    public double max() {
        return max;
    }

    /** Term names in declaration order; a term's index is its position here. */
    public List<String> termNames() {
        return termNames;
    }

    public MembershipFunction term(int index) {
        return terms.get(index);
    }

    /** The index of the named term, or -1. */
    public int termIndex(String termName) {
        return termNames.indexOf(termName);
    }

    public int termCount() {
        return terms.size();
    }

    /** The value clamped into the universe; NaN is refused, because it would silently fire nothing. */
    public double clamp(double value) {
        if (Double.isNaN(value)) {
            throw new IllegalArgumentException(name + " is NaN");
        }
        return Math.max(min, Math.min(max, value));
    }
}
