#!/usr/bin/env bash
# The fuzzy controller's benchmarks (docs/benchmarks.md, "Fuzzy control"):
#   scripts/benchmark-smoothing.sh         the jitter-against-lag table (about 10 s)
#   scripts/benchmark-smoothing.sh --jmh   the per-frame cost under JMH (about 30 s)
# Compiles the client and its tests without installing anything, then runs from target/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cp_file="$root/client/target/bench-classpath.txt"
mvn -B -q -pl client -am test-compile dependency:build-classpath \
  -Dmdep.includeScope=test -Dmdep.outputFile="$cp_file"
# The reactor's own modules come from their target/ folders, never from ~/.m2.
cp="$root/client/target/test-classes:$root/client/target/classes:$root/common-protocol/target/classes:$(cat "$cp_file")"
if [ "${1:-}" = "--jmh" ]; then
  exec java -cp "$cp" org.openjdk.jmh.Main 'org.glovearm.client.bench.FuzzyControllerBenchmark' "${@:2}"
fi
exec java -cp "$cp" org.glovearm.client.bench.SmoothingBenchmark "$@"
