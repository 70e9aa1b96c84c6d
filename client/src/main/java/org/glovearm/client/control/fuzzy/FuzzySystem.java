// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;

/**
 * A Mamdani fuzzy system: AND = min, OR = max, implication = min (clip), aggregation = max, and
 * the exact centroid over each output's universe. Inputs are clamped to their universes first, so
 * a hand beyond the last set still fires the outermost rule instead of none.
 *
 * <p>Pure logic, no I/O. An instance keeps scratch buffers and is therefore not thread-safe: give
 * each thread its own (see {@link #copy()}). Built by {@link Fcl} from a rule file.
 */
public final class FuzzySystem {
    private final String name;
    private final List<LinguisticVariable> inputs;
    private final List<LinguisticVariable> outputs;
    private final List<Rule> rules;
    private final double[][] degrees;
    private final double[][] activations;
    private final Centroid[] centroids;

    public FuzzySystem(String name, List<LinguisticVariable> inputs, List<LinguisticVariable> outputs, List<Rule> rules) {
        this.name = name;
        this.inputs = List.copyOf(inputs);
        this.outputs = List.copyOf(outputs);
        this.rules = List.copyOf(rules);
        checkRules();
        this.degrees = new double[inputs.size()][];
        for (int i = 0; i < inputs.size(); i++) {
            degrees[i] = new double[inputs.get(i).termCount()];
        }
        this.activations = new double[outputs.size()][];
        this.centroids = new Centroid[outputs.size()];
        for (int o = 0; o < outputs.size(); o++) {
            activations[o] = new double[outputs.get(o).termCount()];
            centroids[o] = new Centroid(outputs.get(o));
        }
    }

    private void checkRules() {
        for (Rule rule : rules) {
            for (int k = 0; k < rule.outputs().length; k++) {
                int o = rule.outputs()[k];
                if (o < 0 || o >= outputs.size() || rule.outputTerms()[k] < 0
                        || rule.outputTerms()[k] >= outputs.get(o).termCount()) {
                    throw new IllegalArgumentException("rule " + rule.label() + " names an unknown output term");
                }
            }
        }
    }

    /** A fresh instance over the same definition, with its own scratch buffers. */
    public FuzzySystem copy() {
        return new FuzzySystem(name, inputs, outputs, rules);
    }

    public String name() {
        return name;
    }

    public List<LinguisticVariable> inputs() {
        return inputs;
    }

    public List<LinguisticVariable> outputs() {
        return outputs;
    }

    public List<Rule> rules() {
        return rules;
    }

    /** Index of the named input, or -1. */
    public int inputIndex(String inputName) {
        return indexOf(inputs, inputName);
    }

    /** Index of the named output, or -1. */
    public int outputIndex(String outputName) {
        return indexOf(outputs, outputName);
    }

    private static int indexOf(List<LinguisticVariable> variables, String wanted) {
        for (int i = 0; i < variables.size(); i++) {
            if (variables.get(i).name().equals(wanted)) {
                return i;
            }
        }
        return -1;
    }

    /**
     * Evaluates every output.
     *
     * @param inputValues one value per input, in declaration order; clamped to each universe
     * @return per output, the centroid, or empty where no rule fired for that output
     */
    public List<OptionalDouble> evaluate(double... inputValues) {
        double[] crisp = new double[outputs.size()];
        evaluateInto(inputValues, crisp);
        List<OptionalDouble> result = new ArrayList<>(crisp.length);
        for (double value : crisp) {
            result.add(Double.isNaN(value) ? OptionalDouble.empty() : OptionalDouble.of(value));
        }
        return result;
    }

    /**
     * The allocation-free form of {@link #evaluate}, for the per-frame path: writes each output's
     * centroid into crispOutputs, and NaN where no rule fired for that output (the caller must
     * then hold its last value; NaN can never be a centroid, so it cannot be mistaken for one).
     */
    public void evaluateInto(double[] inputValues, double[] crispOutputs) {
        if (inputValues.length != inputs.size() || crispOutputs.length != outputs.size()) {
            throw new IllegalArgumentException(name + " takes " + inputs.size() + " inputs and "
                    + outputs.size() + " outputs, got " + inputValues.length + " and " + crispOutputs.length);
        }
        fuzzify(inputValues);
        for (double[] terms : activations) {
            java.util.Arrays.fill(terms, 0);
        }
        for (Rule rule : rules) {
            double strength = rule.antecedent().strength(degrees);
            int[] outs = rule.outputs();
            int[] terms = rule.outputTerms();
            for (int k = 0; k < outs.length; k++) {
                double[] accumulated = activations[outs[k]];
                accumulated[terms[k]] = Math.max(accumulated[terms[k]], strength);
            }
        }
        for (int o = 0; o < outputs.size(); o++) {
            crispOutputs[o] = centroids[o].of(activations[o]);
        }
    }

    private void fuzzify(double[] inputValues) {
        for (int i = 0; i < inputs.size(); i++) {
            LinguisticVariable input = inputs.get(i);
            double x = input.clamp(inputValues[i]);
            for (int t = 0; t < input.termCount(); t++) {
                degrees[i][t] = input.term(t).degree(x);
            }
        }
    }
}
