#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the committed synthetic glove videos and their ground truth in test-videos/.
# Deterministic: the same code writes the same bytes (a sim test checks this).
set -euo pipefail
cd "$(dirname "$0")/.."
exec java -cp "sim/target/sim-0.1.0-SNAPSHOT.jar:sim/target/lib/*" org.glovearm.sim.video.GenerateVideos --out test-videos "$@"
