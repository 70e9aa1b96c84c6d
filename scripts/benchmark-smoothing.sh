#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The fuzzy controller's benchmarks (docs/benchmarks.md, "Fuzzy control"):
#   scripts/benchmark-smoothing.sh              the jitter-against-lag table (about 10 s of compute)
#   scripts/benchmark-smoothing.sh --cpu-time   per-frame cost in CPU time (about 20 s)
#   scripts/benchmark-smoothing.sh --wrist-claw the wrist's and the claw's figures (issue 15, a few seconds)
# The per-frame cost under JMH: scripts/benchmark.sh FuzzyControllerBenchmark.
# Compiles the modules it needs first (no install).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
source scripts/test-classpath.sh
if [ "${1:-}" = "--cpu-time" ]; then
  exec java -cp "$cp" org.glovearm.client.bench.FrameCpuTime
fi
if [ "${1:-}" = "--wrist-claw" ]; then
  exec java -cp "$cp" org.glovearm.client.bench.WristClawBenchmark
fi
exec java -cp "$cp" org.glovearm.client.bench.SmoothingBenchmark "$@"
