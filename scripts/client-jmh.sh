#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the client's JMH benchmarks (client/src/test/java/org/glovearm/client/bench) on the test
# class path; arguments go to JMH (e.g. a benchmark name pattern). Compiles first, in the reactor,
# so the class path holds this tree's modules and never stale copies from ~/.m2.
set -euo pipefail
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}" # OpenCV's native warnings off; set it to INFO to see them
cd "$(dirname "$0")/.."
cp_file=$(mktemp)
trap 'rm -f "$cp_file"' EXIT
mvn -B -q -pl client -am test-compile dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile="$cp_file" >/dev/null
exec java -Djava.library.path=/usr/lib/jni -cp "client/target/test-classes:client/target/classes:$(cat "$cp_file")" \
  org.openjdk.jmh.Main "${@:-org.glovearm.client.bench}"
