#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The vision accuracy table: the default and the paper detector side by side on the committed
# videos (test-videos/) and on the extended set, generated into a temporary folder.
# Usage: scripts/vision-accuracy.sh [VIDEO_DIR] [--no-extended]
set -euo pipefail
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}" # OpenCV's native warnings off; set it to INFO to see them
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
source scripts/test-classpath.sh
exec java -Djava.library.path=/usr/lib/jni -cp "$cp" org.glovearm.client.bench.AccuracyMain "$@"
