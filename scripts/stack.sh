# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by demo.sh and client-benchmark.sh: starts the parts of a no-hardware glovearm set-up in
# a scratch folder and stops them on exit. Each start_* leaves the serial device the client opens
# at $run/client; start_server sets $server_port and $source_token.
# Callers set `run` (a scratch folder) before sourcing, and `cd` to the repository root. A caller
# that measures the client sets `rig_nice` (default 0): the arm, its pty and the server then run at
# that lower priority, as they would on machines of their own, so they do not take a core from
# the client being measured.

pids=()
rig=(nice -n "${rig_nice:-0}")
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$run"
}
trap cleanup EXIT INT TERM

# The real firmware ELF in the simavr harness, which makes the pty and links it at $run/client.
start_firmware_arm() {
  "${rig[@]}" build/sim/glovearm_sim --link "$run/client" --ignore-stdin --max-wall-s 0 firmware/build/glovearm-simavr.elf \
    >"$run/arm.log" 2>&1 &
  arm_pid=$!
  pids+=("$arm_pid")
  await_client_device
}

# A socat pty pair with the pure-Java simulated arm on its far end.
start_java_arm() {
  "${rig[@]}" socat "pty,raw,echo=0,link=$run/arm" "pty,raw,echo=0,link=$run/client" 2>"$run/socat.log" &
  pids+=($!)
  for _ in $(seq 100); do [ -e "$run/arm" ] && [ -e "$run/client" ] && break; sleep 0.05; done
  [ -e "$run/arm" ] || { echo "socat made no pty pair" >&2; cat "$run/socat.log" >&2; exit 1; }
  "${rig[@]}" java -jar sim/target/sim-0.1.0-SNAPSHOT.jar --port "$run/arm" --quiet >"$run/arm.log" 2>&1 &
  arm_pid=$!
  pids+=("$arm_pid")
  await_client_device
}

await_client_device() {
  for _ in $(seq 100); do [ -e "$run/client" ] && break; sleep 0.05; done
  [ -e "$run/client" ] || { echo "no serial device for the arm" >&2; cat "$run/arm.log" >&2; exit 1; }
  sleep 0.3 # let the arm open its end before the client's first line
}

# The server on loopback, any free port, extra options passed on; it makes its tokens at first start.
start_server() {
  "${rig[@]}" java -jar server/target/server-0.1.0-SNAPSHOT.jar --bind 127.0.0.1 --port 0 --data-dir "$run/server" "$@" \
    >"$run/server.log" 2>&1 &
  pids+=($!)
  server_port=""
  for _ in $(seq 200); do
    server_port=$(sed -n 's/^glovearm server on port \([0-9]*\),.*/\1/p' "$run/server.log")
    [ -n "$server_port" ] && break
    sleep 0.05
  done
  [ -n "$server_port" ] || { echo "the server did not start" >&2; cat "$run/server.log" >&2; exit 1; }
  source_token=$(sed -n 's/^source=//p' "$run/server/tokens.properties")
}
