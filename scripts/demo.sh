#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job on embedded defaults, with no hardware: the server on loopback, a simulated arm
# behind a pseudo-terminal, and the client replaying a bundled glove video into both. Prints the
# (x,y,z) stream, a summary, and writes the paper's Fig. 2 and Fig. 3 for one frame into build/demo/.
# Environment:
#   DEMO_VIDEO  a video under test-videos/ (default: the circle with bright, flickering ambient light)
#   DEMO_FRAME  the frame drawn in the figures (default 30)
#   DEMO_ARM    firmware (default): the real ATmega328p firmware running in the simavr emulator,
#               whose servo pulse widths are measured; java: the pure-Java simulated arm on a socat pty
#   DEMO_KEEP   1: after the replay, keep the server, its web app and the arm up until Ctrl-C (to look
#               at the web app, or to run the client or doctor against the arm yourself)
set -euo pipefail
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}" # OpenCV's native warnings off; set it to INFO to see them
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
video=${DEMO_VIDEO:-test-videos/circle_640x480_ambient.avi}
frame=${DEMO_FRAME:-30}
out=build/demo
mkdir -p "$out"
run=$(mktemp -d /tmp/glovearm-demo.XXXXXX)
# shellcheck source=scripts/stack.sh
. scripts/stack.sh

arm_kind=${DEMO_ARM:-firmware}
case "$arm_kind" in
  firmware) start_firmware_arm ;; # the ATmega328p firmware in simavr; pulse widths measured
  java) start_java_arm ;;         # the pure-Java twin on a socat pty
  *) echo "demo: DEMO_ARM is firmware or java, not $arm_kind" >&2; exit 2 ;;
esac
keep=${DEMO_KEEP:-0}
start_server --web-port 0 --controller-link
port=$server_port
token=$source_token
web_link=""
for _ in $(seq 40); do # the server prints its web app's links (first start) just after its own line
  web_link=$(sed -n 's/^glovearm web app, to watch and control (keep it to yourself): //p' "$run/server.log")
  [ -n "$web_link" ] && break
  sleep 0.05
done
echo "demo: server on 127.0.0.1:$port, $arm_kind arm on $run/client"
if [ -n "$web_link" ]; then
  if [ "$keep" = 1 ]; then when="until Ctrl-C"; else when="while the demo runs; DEMO_KEEP=1 keeps it up"; fi
  echo "demo: web app (this machine's browser) at $web_link ($when)"
fi

# The client replays the video at its own frame rate into the arm and the server.
GLOVEARM_TOKEN="$token" java -Djava.library.path=/usr/lib/jni -jar client/target/client-0.1.0-SNAPSHOT.jar \
  --video "$video" --serial "$run/client" --server "127.0.0.1:$port" --name glove \
  --trace "$out/trace.csv" --figures "$out" --figure-frame "$frame"

if [ "$keep" != 1 ]; then
  kill "$arm_pid" 2>/dev/null || true
  wait "$arm_pid" 2>/dev/null || true
fi
if [ "$arm_kind" = firmware ]; then
  # The last measured pulse width of each servo channel, in emulated time (docs/protocol.md).
  grep '^pulse ' "$run/arm.log" | awk '{ for (i = 2; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = kv[2] }
      last[f["ch"]] = f["width_us"]; n++ }
      END { printf "demo: firmware pulse widths (us):"; for (c = 0; c < 5; c++) printf " ch%d=%s", c, (c in last ? last[c] : "-");
            printf "  (%d width changes measured)\n", n }'
else
  grep "accepted" "$run/arm.log" | sed 's/^/demo: /' || true
fi
echo "demo: trace in $out/trace.csv, figures in $out/fig2-binary.png and $out/fig3-annotated.png"
echo "demo: next, with hardware: wire the glove and the arm (README, \"Wiring\"), flash the board"
echo "      (make -C firmware flash PORT=/dev/ttyACM0) and check the set-up with the client's doctor:"
echo "      java -Djava.library.path=/usr/lib/jni -jar client/target/client-0.1.0-SNAPSHOT.jar doctor --serial /dev/ttyACM0"
if [ "$keep" = 1 ]; then
  echo "demo: DEMO_KEEP=1: the server (127.0.0.1:$port, source token $token), its web app and the arm"
  echo "      (serial device $run/client) stay up; Ctrl-C ends the demo and removes $run"
  wait "$arm_pid" || true # until Ctrl-C (the EXIT/INT trap stops everything) or the arm ends
fi
