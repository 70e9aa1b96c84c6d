// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

/**
 * One Mamdani rule: IF antecedent THEN output IS term (several consequents share the antecedent).
 *
 * @param label        the rule's label from the file ("1" for RULE 1), for messages
 * @param antecedent   the condition
 * @param outputs      output variable index of each consequent
 * @param outputTerms  term index (within that output) of each consequent
 */
public record Rule(String label, Antecedent antecedent, int[] outputs, int[] outputTerms) {
    public Rule {
        if (outputs.length == 0 || outputs.length != outputTerms.length) {
            throw new IllegalArgumentException("rule " + label + " needs at least one consequent");
        }
        outputs = outputs.clone();
        outputTerms = outputTerms.clone();
    }
}
