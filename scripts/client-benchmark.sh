#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Client latency and footprint benchmark (docs/benchmarks.md, "Client application"): the client
# replays a 640x480 glove video at its own 30 fps with -Xmx64m into a simulated arm behind a pty
# and into the server on loopback, writes its trace (with per-frame latencies) and prints p50/p99
# and its resident memory, sampled every second from /proc.
# Needs `mvn -B -q -DskipTests package` first. Environment: FRAMES (default 1800 = 60 s),
# JAVA_OPTS and REALTIME_PRIORITY (default: those of client/src/deb/glovearm-client.service),
# RIG_NICE (default 10), CLIENT_ARGS (more options for the client, e.g. --warmup-frames 0).
set -euo pipefail
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}" # OpenCV's native warnings off; set it to INFO to see them
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
frames=${FRAMES:-1800}
# The client runs as its systemd unit runs it: the unit's JAVA_OPTS and other Environment= lines
# (JAVA_OPTS set here replaces the unit's; e.g. JAVA_OPTS=-Xmx64m for the JVM's defaults).
unit=client/src/deb/glovearm-client.service
java_opts=${JAVA_OPTS:-$(sed -n 's/^Environment="JAVA_OPTS=\(.*\)"$/\1/p' "$unit")}
while IFS= read -r assignment; do
  export "${assignment?}"
done < <(sed -n 's/^Environment=\([A-Z_][A-Z0-9_]*=[^" ]*\)$/\1/p' "$unit")
out=build/client-bench
mkdir -p "$out"
run=$(mktemp -d /tmp/glovearm-bench.XXXXXX)
# The simulated arm and the server stand in for a board and a PC of their own: at nice 10 they
# do not take a core from the client being measured (RIG_NICE=0 measures them competing).
rig_nice=${RIG_NICE:-10}
# shellcheck source=scripts/stack.sh
. scripts/stack.sh

video="$out/circle_640x480_ambient.avi"
if [ ! -f "$video" ] || [ "$(cat "$out/frames" 2>/dev/null)" != "$frames" ]; then
  java -cp "sim/target/sim-0.1.0-SNAPSHOT.jar:sim/target/lib/*" org.glovearm.sim.video.GenerateVideos \
    --out "$out" --only circle_640x480_ambient --frames "$frames" >/dev/null
  echo "$frames" >"$out/frames"
fi

start_java_arm
start_server
port=$server_port
token=$source_token

# The capture thread runs at the real-time priority its systemd unit gives it (ExecStart's
# --realtime-priority, allowed there by LimitRTPRIO=; here root may set it).
rt_priority=$(sed -n 's/^ExecStart=.*--realtime-priority[= ]\([0-9]*\).*/\1/p' "$unit")
rt_priority=${REALTIME_PRIORITY:-${rt_priority:-0}}
# shellcheck disable=SC2086 # JAVA_OPTS and CLIENT_ARGS are lists of options
GLOVEARM_TOKEN="$token" java $java_opts -Djava.library.path=/usr/lib/jni -jar client/target/client-0.1.0-SNAPSHOT.jar \
  --video "$video" --serial "$run/client" --server "127.0.0.1:$port" \
  --trace "$out/trace.csv" --realtime-priority "$rt_priority" ${CLIENT_ARGS:-} --quiet \
  >"$out/client.out" 2>"$out/client.err" &
client=$!
pids+=($client)
# Beside it, in the same minutes and at the same priority, the machine's own tail (NoiseFloor).
noise_s=$(( frames / 30 ))
if [ "$rt_priority" -gt 0 ]; then noise_rt=(chrt --rr "$rt_priority"); else noise_rt=(); fi
"${noise_rt[@]}" java -Xmx16m -cp client/target/test-classes org.glovearm.client.bench.NoiseFloor \
  "$noise_s" 33.333 400 256 >"$out/noise.out" 2>&1 &
noise=$!
pids+=($noise)
peak_kb=0
samples=()
fault_samples=()
while kill -0 "$client" 2>/dev/null; do
  rss_kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$client/status" 2>/dev/null || true)
  # Minor page faults (field 10 of stat): memory touched for the first time, which is costly
  # inside a virtual machine whose host backs guest memory lazily.
  faults=$(awk '{print $10}' "/proc/$client/stat" 2>/dev/null || true)
  if [ -n "$rss_kb" ] && [ -n "$faults" ]; then
    fault_samples+=("$faults")
    samples+=("$rss_kb")
    [ "$rss_kb" -gt "$peak_kb" ] && peak_kb=$rss_kb
  fi
  sleep 1
done
wait "$client"
wait "$noise" || true
grep '^client: ' "$out/client.out"
cat "$out/noise.out"
n=${#samples[@]}
echo "benchmark: JVM options: $java_opts; MALLOC_ARENA_MAX=${MALLOC_ARENA_MAX:-unset}; capture thread real-time priority $rt_priority (0: none), simulated arm and server at nice $rig_nice"
grep -E '^client: (capture thread|warmed up)' "$out/client.err" || true
echo "benchmark: resident memory (VmRSS, sampled each second, $n samples): after 5 s $(( ${samples[4]:-0} / 1024 )) MB," \
  "at the end $(( ${samples[$((n - 1))]:-0} / 1024 )) MB, peak $(( peak_kb / 1024 )) MB"
if [ "$n" -gt 6 ]; then
  echo "benchmark: minor page faults from 5 s to the end: $(( fault_samples[n - 1] - fault_samples[4] )) in $(( n - 5 )) s"
fi
echo "benchmark: trace in $out/trace.csv"
