#!/usr/bin/env bash
# The fuzzy controller's jitter-against-lag table (docs/benchmarks.md, "Fuzzy control"), about
# 10 s of compute. Its per-frame cost under JMH: scripts/benchmark.sh FuzzyControllerBenchmark.
# Compiles the modules it needs first (no install).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
source scripts/test-classpath.sh
exec java -cp "$cp" org.glovearm.client.bench.SmoothingBenchmark "$@"
