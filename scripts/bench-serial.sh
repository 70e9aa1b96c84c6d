#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Serial link benchmark: commands/s over the emulated 9600-bps link to the real firmware (simavr at
# real-time speed), raw streaming on the port and the client's SerialArmLink (what submit costs the
# caller). Usage: scripts/bench-serial.sh [commands per run]
# Needs `make firmware` (the ELF and the harness); builds the client's test classes itself.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mvn -B -q -pl client -am test-compile
mvn -B -q -pl client dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile=target/bench-classpath.txt
cp="client/target/test-classes:client/target/classes:common-protocol/target/classes:$(cat client/target/bench-classpath.txt)"
exec java -Dglovearm.repo.root="$root" -cp "$cp" org.glovearm.client.bench.SerialLinkBenchmark "$@"
