#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Golden tables for glovearm's fuzzy engine, computed by scikit-fuzzy 0.5.0.

Reads an FCL rule file (the subset docs/fuzzy.md describes) with a reader of its own, written
apart from the Java parser so the two cannot share a mistake, builds the same Mamdani system in
skfuzzy.control (AND=min, OR=max, NOT=1-x, clip implication, max accumulation, centroid) and
evaluates it over a grid of inputs that runs past both ends of each universe (to check clamping).
Writes CSV: one row per grid point, inputs then outputs; "none" where no rule fired for an output.

    python3 tools/fuzzy/fcl_oracle.py FILE.fcl OUT.csv [--steps N] [--margin M]

tools/fuzzy/regenerate.sh regenerates every table the Java tests read.
"""
import argparse
import csv
import re
import sys

import numpy as np
import skfuzzy as fuzz
from skfuzzy import control as ctrl

TOKEN = re.compile(r"\s+|\(\*.*?\*\)|//[^\n]*|(:=|\.\.|[:;(),])|([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)|([A-Za-z_]\w*)", re.S)
INPUT_SAMPLES = 4001     # per input universe, plus every breakpoint
OUTPUT_SAMPLES = 30001   # per output universe (0.01 deg steps on 300 deg), plus every breakpoint


def tokens(text):
    out, pos = [], 0
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m:
            sys.exit(f"cannot read FCL near: {text[pos:pos + 30]!r}")
        pos = m.end()
        sym, num, word = m.groups()
        if sym:
            out.append(sym)
        elif num:
            out.append(float(num))
        elif word:
            out.append(word)
    return out


class Reader:
    def __init__(self, toks):
        self.t, self.i = toks, 0

    def take(self):
        self.i += 1
        return self.t[self.i - 1]

    def peek(self):
        return self.t[self.i]

    def expect(self, want):
        got = self.take()
        if str(got).upper() != want.upper():
            sys.exit(f"expected {want}, found {got}")


def read_fcl(text):
    r = Reader(tokens(text))
    r.expect("FUNCTION_BLOCK")
    r.take()
    inputs, outputs, variables, rules = [], [], {}, []
    while str(r.peek()).upper() != "END_FUNCTION_BLOCK":
        word = str(r.take()).upper()
        if word in ("VAR_INPUT", "VAR_OUTPUT"):
            while str(r.peek()).upper() != "END_VAR":
                name = r.take()
                r.expect(":"), r.expect("REAL"), r.expect(";")
                (inputs if word == "VAR_INPUT" else outputs).append(name)
            r.take()
        elif word in ("FUZZIFY", "DEFUZZIFY"):
            name = r.take()
            var = {"terms": {}}
            while str(r.peek()).upper() not in ("END_FUZZIFY", "END_DEFUZZIFY"):
                item = str(r.take()).upper()
                if item == "TERM":
                    term = r.take()
                    r.expect(":=")
                    var["terms"][term] = read_shape(r)
                elif item == "RANGE":
                    r.expect(":="), r.expect("(")
                    lo = r.take()
                    r.expect("..")
                    hi = r.take()
                    r.expect(")"), r.expect(";")
                    var["range"] = (lo, hi)
                elif item == "METHOD":
                    r.expect(":"), r.expect("COG"), r.expect(";")
                else:
                    sys.exit(f"unsupported item {item}")
            r.take()
            variables[name] = var
        elif word == "RULEBLOCK":
            r.take()
            while str(r.peek()).upper() != "END_RULEBLOCK":
                item = str(r.take()).upper()
                if item in ("AND", "OR", "ACT", "ACCU"):
                    r.expect(":")
                    op = str(r.take()).upper()
                    if op != {"AND": "MIN", "OR": "MAX", "ACT": "MIN", "ACCU": "MAX"}[item]:
                        sys.exit(f"unsupported {item} : {op}")
                    r.expect(";")
                elif item == "RULE":
                    r.take()
                    r.expect(":"), r.expect("IF")
                    cond = read_or(r)
                    r.expect("THEN")
                    then = []
                    while True:
                        out = r.take()
                        r.expect("IS")
                        then.append((out, r.take()))
                        if r.peek() != ",":
                            break
                        r.take()
                    r.expect(";")
                    rules.append((cond, then))
                else:
                    sys.exit(f"unsupported rule block item {item}")
            r.take()
        else:
            sys.exit(f"unsupported section {word}")
    return inputs, outputs, variables, rules


def read_shape(r):
    kind = r.peek()
    if str(kind).lower() == "trian":
        r.take()
        shape = ("trian", [r.take(), r.take(), r.take()])
    elif str(kind).lower() == "trape":
        r.take()
        shape = ("trape", [r.take(), r.take(), r.take(), r.take()])
    else:
        pts = []
        while r.peek() == "(":
            r.take()
            x = r.take()
            r.expect(",")
            y = r.take()
            r.expect(")")
            pts.append((x, y))
        shape = ("points", pts)
    r.expect(";")
    return shape


def read_or(r):
    node = read_and(r)
    while str(r.peek()).upper() == "OR":
        r.take()
        node = ("or", node, read_and(r))
    return node


def read_and(r):
    node = read_primary(r)
    while str(r.peek()).upper() == "AND":
        r.take()
        node = ("and", node, read_primary(r))
    return node


def read_primary(r):
    if r.peek() == "(":
        r.take()
        node = read_or(r)
        r.expect(")")
        return node
    var = r.take()
    r.expect("IS")
    negated = str(r.peek()).upper() == "NOT"
    if negated:
        r.take()
    return ("is", var, r.take(), negated)


def breakpoints(shape):
    kind, params = shape
    return [p[0] for p in params] if kind == "points" else list(params)


def membership(universe, shape):
    kind, params = shape
    if kind == "trian":
        return fuzz.trimf(universe, params)
    if kind == "trape":
        return fuzz.trapmf(universe, params)
    xs = [p[0] for p in params]
    ys = [p[1] for p in params]
    return np.interp(universe, xs, ys)


def universe(var, samples):
    lo, hi = var["range"]
    points = [x for shape in var["terms"].values() for x in breakpoints(shape) if lo <= x <= hi]
    return np.union1d(np.linspace(lo, hi, samples), points)


def build(inputs, outputs, variables, rules):
    ants = {}
    for name in inputs:
        ants[name] = ctrl.Antecedent(universe(variables[name], INPUT_SAMPLES), name)
        for term, shape in variables[name]["terms"].items():
            ants[name][term] = membership(ants[name].universe, shape)
    cons = {}
    for name in outputs:
        cons[name] = ctrl.Consequent(universe(variables[name], OUTPUT_SAMPLES), name, defuzzify_method="centroid")
        for term, shape in variables[name]["terms"].items():
            cons[name][term] = membership(cons[name].universe, shape)

    def antecedent(node):
        if node[0] == "is":
            term = ants[node[1]][node[2]]
            return ~term if node[3] else term
        left, right = antecedent(node[1]), antecedent(node[2])
        return left & right if node[0] == "and" else left | right

    sk_rules = [ctrl.Rule(antecedent(cond), [cons[o][t] for o, t in then]) for cond, then in rules]
    return ctrl.ControlSystem(sk_rules)


def evaluate(system, inputs, outputs, point):
    sim = ctrl.ControlSystemSimulation(system, clip_to_bounds=True, cache=False)
    for name, value in zip(inputs, point):
        sim.input[name] = value
    sim.compute()
    row = []
    for name in outputs:
        row.append(f"{sim.output[name]:.9f}" if name in sim.output else "none")
    return row


def grid(inputs, variables, steps, margin):
    axes = []
    for name in inputs:
        lo, hi = variables[name]["range"]
        pad = (hi - lo) * margin
        axes.append(np.linspace(lo - pad, hi + pad, steps))
    return np.array(np.meshgrid(*axes, indexing="ij")).reshape(len(inputs), -1).T


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fcl")
    parser.add_argument("csv")
    parser.add_argument("--steps", type=int, default=61, help="grid points per input axis")
    parser.add_argument("--margin", type=float, default=0.1, help="grid runs this fraction past each universe end")
    args = parser.parse_args()
    with open(args.fcl, encoding="utf-8") as f:
        inputs, outputs, variables, rules = read_fcl(f.read())
    system = build(inputs, outputs, variables, rules)
    with open(args.csv, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(inputs + outputs)
        for point in grid(inputs, variables, args.steps, args.margin):
            out.writerow([f"{v:.9f}" for v in point] + evaluate(system, inputs, outputs, point))


if __name__ == "__main__":
    main()
