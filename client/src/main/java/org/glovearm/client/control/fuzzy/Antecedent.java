// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

/**
 * The IF part of a rule: a tree of "variable IS term" leaves joined by AND (min) and OR (max),
 * evaluated on the degrees the inputs were fuzzified to.
 */
public sealed interface Antecedent {
    /**
     * @param degrees degrees[input][term] for the current inputs
     * @return the rule's firing strength, 0..1
     */
    double strength(double[][] degrees);

    /** "input IS term", optionally negated ("IS NOT": 1 - degree). */
    record Is(int input, int term, boolean negated) implements Antecedent {
        @Override
        public double strength(double[][] degrees) {
            double degree = degrees[input][term];
            return negated ? 1 - degree : degree;
        }
    }

    /** Both sides: the minimum. */
    record And(Antecedent left, Antecedent right) implements Antecedent {
        @Override
        public double strength(double[][] degrees) {
            return Math.min(left.strength(degrees), right.strength(degrees));
        }
    }

    /** Either side: the maximum. */
    record Or(Antecedent left, Antecedent right) implements Antecedent {
        @Override
        public double strength(double[][] degrees) {
            return Math.max(left.strength(degrees), right.strength(degrees));
        }
    }
}
