#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the JMH benchmarks of the client's test tree (client/src/test/java/org/glovearm/client/bench).
# Usage: scripts/benchmark.sh [JMH arguments...]   e.g. scripts/benchmark.sh VisionBenchmark
# Without arguments runs VisionBenchmark. Compiles the modules it needs first (no install).
set -euo pipefail
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}" # OpenCV's native warnings off; set it to INFO to see them
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
source scripts/test-classpath.sh
args=("$@")
if [ ${#args[@]} -eq 0 ]; then args=(VisionBenchmark); fi
exec java -Djava.library.path=/usr/lib/jni -cp "$cp" org.openjdk.jmh.Main "${args[@]}"
