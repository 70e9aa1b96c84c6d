#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pictures of a rule file for docs/fuzzy.md: every variable's sets, and the control curves or
surface computed by scikit-fuzzy (the same oracle as the golden tables).

    python3 tools/fuzzy/plot_fcl.py FILE.fcl OUT_DIR [--surface OUTPUT]

Writes OUT_DIR/<block>-sets.png and OUT_DIR/<block>-curves.png (each output against each input,
the other inputs at 0); with --surface, also OUT_DIR/<block>-<OUTPUT>-surface.png over both inputs.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fcl_oracle import build, evaluate, membership, read_fcl  # noqa: E402


def plot_sets(name, inputs, outputs, variables, path):
    names = inputs + outputs
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.2 * len(names)))
    for ax, var_name in zip(np.atleast_1d(axes), names):
        var = variables[var_name]
        lo, hi = var["range"]
        x = np.linspace(lo, hi, 2001)
        for term, shape in var["terms"].items():
            ax.plot(x, membership(x, shape), label=term)
        kind = "input" if var_name in inputs else "output"
        ax.set_title(f"{var_name} ({kind}), universe {lo:g} .. {hi:g}")
        ax.set_ylim(-0.05, 1.1)
        ax.set_ylabel("degree")
        if kind == "output":
            ax.axvspan(0, 180, color="0.92", zorder=0)
        ax.legend(loc="upper right", fontsize=8, ncol=len(var["terms"]))
    fig.suptitle(f"{name}: fuzzy sets (grey: the servo's 0..180 deg)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def plot_curves(name, inputs, outputs, variables, system, path):
    fig, axes = plt.subplots(1, len(inputs), figsize=(5 * len(inputs), 3.8), squeeze=False)
    for ax, swept in zip(axes[0], inputs):
        lo, hi = variables[swept]["range"]
        xs = np.linspace(lo, hi, 201)
        for out_index, out_name in enumerate(outputs):
            ys = []
            for x in xs:
                point = [x if n == swept else 0.0 for n in inputs]
                value = evaluate(system, inputs, outputs, point)[out_index]
                ys.append(np.nan if value == "none" else min(180.0, max(0.0, float(value))))
            ax.plot(xs, ys, label=out_name)
        ax.set_xlabel(f"{swept} (other inputs 0)")
        ax.set_ylabel("angle (deg, clamped to 0..180)")
        ax.set_ylim(-5, 185)
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.suptitle(f"{name}: control curves (scikit-fuzzy)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def plot_surface(name, inputs, outputs, variables, system, output, path):
    (a, b), out_index = inputs[:2], outputs.index(output)
    xs = np.linspace(*variables[a]["range"], 41)
    ys = np.linspace(*variables[b]["range"], 41)
    zs = np.full((len(ys), len(xs)), np.nan)
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            value = evaluate(system, inputs, outputs, [x, y])[out_index]
            if value != "none":
                zs[j, i] = min(180.0, max(0.0, float(value)))
    fig, ax = plt.subplots(figsize=(6.5, 5))
    mesh = ax.pcolormesh(xs, ys, zs, shading="nearest", cmap="viridis", vmin=0, vmax=180)
    fig.colorbar(mesh, label=f"{output} (deg); white: no rule fired")
    ax.set_xlabel(a)
    ax.set_ylabel(b)
    ax.set_title(f"{name}: {output} over {a} and {b}")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fcl")
    parser.add_argument("out_dir")
    parser.add_argument("--surface", action="append", default=[], help="output to draw over the first two inputs")
    args = parser.parse_args()
    with open(args.fcl, encoding="utf-8") as f:
        text = f.read()
    inputs, outputs, variables, rules = read_fcl(text)
    name = os.path.splitext(os.path.basename(args.fcl))[0]
    system = build(inputs, outputs, variables, rules)
    os.makedirs(args.out_dir, exist_ok=True)
    plot_sets(name, inputs, outputs, variables, os.path.join(args.out_dir, f"{name}-sets.png"))
    plot_curves(name, inputs, outputs, variables, system, os.path.join(args.out_dir, f"{name}-curves.png"))
    for output in args.surface:
        plot_surface(name, inputs, outputs, variables, system, output,
                     os.path.join(args.out_dir, f"{name}-{output}-surface.png"))


if __name__ == "__main__":
    main()
