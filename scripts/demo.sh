#!/usr/bin/env bash
# The main job on embedded defaults, with no hardware: the server on loopback, a simulated arm
# behind a pseudo-terminal, and the client replaying a bundled glove video into both. Prints the
# (x,y,z) stream, a summary, and writes the paper's Fig. 2 and Fig. 3 for one frame into build/demo/.
# Environment:
#   DEMO_VIDEO  a video under test-videos/ (default: the circle with bright, flickering ambient light)
#   DEMO_FRAME  the frame drawn in the figures (default 30)
#   DEMO_ARM    firmware (default): the real ATmega328p firmware running in the simavr emulator,
#               whose servo pulse widths are measured; java: the pure-Java simulated arm on a socat pty
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
video=${DEMO_VIDEO:-test-videos/circle_640x480_ambient.avi}
frame=${DEMO_FRAME:-30}
out=build/demo
mkdir -p "$out"
run=$(mktemp -d /tmp/glovearm-demo.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$run"
}
trap cleanup EXIT INT TERM

arm_kind=${DEMO_ARM:-firmware}
if [ "$arm_kind" = firmware ]; then
  # 1-2. The firmware ELF in the emulator; the harness makes the pty and links it at $run/client.
  build/sim/glovearm_sim --link "$run/client" --ignore-stdin firmware/build/glovearm-simavr.elf \
    >"$run/arm.log" 2>&1 &
  arm_pid=$!
else
  # 1. A pty pair: the client opens one end as if it were the board's USB serial port.
  socat "pty,raw,echo=0,link=$run/arm" "pty,raw,echo=0,link=$run/client" 2>"$run/socat.log" &
  pids+=($!)
  for _ in $(seq 100); do [ -e "$run/arm" ] && [ -e "$run/client" ] && break; sleep 0.05; done
  [ -e "$run/client" ] || { echo "demo: socat made no pty pair" >&2; cat "$run/socat.log" >&2; exit 1; }
  # 2. The simulated arm on the other end, answering ok / error:N like the firmware.
  java -jar sim/target/sim-0.1.0-SNAPSHOT.jar --port "$run/arm" --quiet >"$run/arm.log" 2>&1 &
  arm_pid=$!
fi
pids+=($arm_pid)
for _ in $(seq 100); do [ -e "$run/client" ] && break; sleep 0.05; done
[ -e "$run/client" ] || { echo "demo: no serial device for the arm" >&2; cat "$run/arm.log" >&2; exit 1; }
sleep 0.3

# 3. The server on loopback, any free port; it generates its role tokens on first start.
java -jar server/target/server-0.1.0-SNAPSHOT.jar --bind 127.0.0.1 --port 0 --data-dir "$run/server" \
  >"$run/server.log" 2>&1 &
pids+=($!)
port=""
for _ in $(seq 200); do
  port=$(sed -n 's/^glovearm server on port \([0-9]*\),.*/\1/p' "$run/server.log")
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "demo: the server did not start" >&2; cat "$run/server.log" >&2; exit 1; }
token=$(sed -n 's/^source=//p' "$run/server/tokens.properties")
echo "demo: server on 127.0.0.1:$port, $arm_kind arm on $run/client"

# 4. The client replays the video at its own frame rate into the arm and the server.
java -Djava.library.path=/usr/lib/jni -jar client/target/client-0.1.0-SNAPSHOT.jar \
  --video "$video" --serial "$run/client" --server "127.0.0.1:$port" --name glove --token "$token" \
  --trace "$out/trace.csv" --figures "$out" --figure-frame "$frame"

kill "$arm_pid" 2>/dev/null || true
wait "$arm_pid" 2>/dev/null || true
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
