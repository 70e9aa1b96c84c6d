#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The server benchmark side by side with Mosquitto (docs/benchmarks.md, "Server").
# Builds the server's test classes, then runs org.glovearm.server.LoadGenerator, which starts the
# glovearm server (its own JVM) and Debian's mosquitto on 127.0.0.1 in turn. Arguments go to the
# generator, e.g.  scripts/bench-server.sh --sources 1,10 --observers 1,100 --seconds 8
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
cp_file=server/target/bench-classpath.txt
mvn -B -q -pl server -am test-compile dependency:build-classpath \
  -Dmdep.outputFile="$here/$cp_file" -Dmdep.includeScope=test >/dev/null
exec java -cp "server/target/test-classes:server/target/classes:common-protocol/target/classes:$(cat "$cp_file")" \
  org.glovearm.server.LoadGenerator "$@"
