#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# make pi-check: the built client package on the Raspberry Pi's userland, under qemu user emulation.
#
# For each architecture in PI_ARCHES (default arm64: Raspberry Pi OS 64-bit; armhf stands in for
# the 32-bit one, approximately: Debian's armhf is ARMv7, Raspbian ARMv6):
#  1. builds, or reuses, a Debian 12 root of that architecture with Debian's own JRE and OpenCV
#     (mmdebstrap --variant=extract: no maintainer scripts, no emulation needed to build it), kept
#     OUTSIDE the repository in PI_CACHE (default /var/cache/glovearm), rebuilt when its recipe
#     changes; the alternatives links libopencv_java460.so needs (libblas.so.3, liblapack.so.3),
#     which the skipped maintainer scripts would have made, are made here;
#  2. unpacks client/target/glovearm-client_*.deb into it with dpkg -x;
#  3. runs the package's launcher command line (its JVM, -jar and library path) with the systemd
#     unit's JAVA_OPTS, as `chroot ROOT qemu-ARCH-static java ...`: no binfmt_misc, no mounts
#     (the launcher script itself cannot run there: its `exec java` would need binfmt_misc);
#     --version; doctor --video and --serial, the serial port a pty whose far end is the
#     simulated arm on the host (jSerialComm must load its ARM native); replays of three committed
#     videos with --trace, each compared with the x86 trace of the same package: LED count,
#     status and angles exact, centre and z within 0.01;
#  4. prints the wall time of each step: a functional check under emulation, not a Pi benchmark.
# Needs root (chroot; a bind mount of /dev/pts in a private mount namespace for the serial check),
# qemu-user-static, mmdebstrap and socat (scripts/debian-packages.txt).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

arches=${PI_ARCHES:-arm64}
cache=${PI_CACHE:-/var/cache/glovearm}
mirror=${PI_MIRROR:-http://deb.debian.org/debian}
security=${PI_SECURITY_MIRROR:-http://deb.debian.org/debian-security}
videos=(rest_640x480 steps_320x240 circle_640x480_ambient)
packages=openjdk-17-jre-headless,libopencv-java
# Bump when the recipe below changes: a cached root of another recipe is rebuilt.
recipe="v1 bookworm $packages $mirror $security"

say() { printf 'pi-check: %s\n' "$*"; }
die() { printf 'pi-check: FAILED: %s\n' "$*" >&2; exit 1; }
now_ms() { date +%s%3N; }

[ "$(id -u)" -eq 0 ] || die "needs root (chroot into the ARM root); run it as root or with sudo"
command -v mmdebstrap >/dev/null || die "mmdebstrap is missing (make deps installs it)"

deb=$(ls client/target/glovearm-client_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || die "no client/target/glovearm-client_*.deb: run make build (or make test) first"
sim_jar=$(ls sim/target/sim-*-SNAPSHOT.jar 2>/dev/null | grep -v -- '-tests' | head -1)
[ -n "$sim_jar" ] || die "no sim/target/sim-*.jar (the simulated arm): run make build first"

work=$(mktemp -d /tmp/pi-check.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# The package's own command line: the launcher's `exec java ... "$@"` without java and "$@",
# and the service's JAVA_OPTS.
launcher_opts() {
  local root=$1 line
  line=$(grep -E '^exec java ' "$root/usr/bin/glovearm-client") || die "no 'exec java' line in the package's launcher"
  line=${line#exec java }
  line=${line//'${JAVA_OPTS:-}'/}
  line=${line//'"$@"'/}
  echo "$line"
}
service_java_opts() {
  local root=$1
  sed -n 's/^Environment="JAVA_OPTS=\(.*\)"$/\1/p' "$root/lib/systemd/system/glovearm-client.service"
}

# x86: the same package unpacked on this machine. Its OpenCV jar is a relative link
# (lib/opencv-4.6.0.jar -> ../../java/opencv.jar, as lintian wants), so the unpacked tree gets
# a link of its own to the host's Debian jar, as dpkg's install would find it.
host=$work/host
mkdir -p "$host"
dpkg -x "$deb" "$host"
mkdir -p "$host/usr/share/java"
ln -sfn /usr/share/java/opencv.jar "$host/usr/share/java/opencv.jar"
read -r -a host_opts <<<"$(service_java_opts "$host")"
read -r -a host_launch <<<"$(launcher_opts "$host" | sed "s|/usr/share/glovearm-client|$host/usr/share/glovearm-client|g")"
t0=$(now_ms)
for v in "${videos[@]}"; do
  java "${host_opts[@]}" "${host_launch[@]}" run --config /dev/null --video "test-videos/$v.avi" --fast \
    --warmup-frames 0 --quiet --trace "$work/$v.x86.csv" >"$work/$v.x86.log" 2>&1 \
    || { cat "$work/$v.x86.log" >&2; die "x86 replay of $v failed"; }
done
say "x86: ${#videos[@]} replays in $(( $(now_ms) - t0 )) ms"

# Trace columns (docs/vision.md): frame,t_ms,leds,cx_px,cy_px,z,x_deg,y_deg,z_deg,status[,latencies]
compare_traces() {
  awk -F, -v tol=0.01 '
    function abs(x) { return x < 0 ? -x : x }
    function close_enough(a, b) { return (a == "" && b == "") || (a != "" && b != "" && abs(a - b) <= tol) }
    FNR == NR { if (FNR > 1) { want[FNR] = $0 }; n = FNR; next }
    FNR > 1 {
      got++
      split(want[FNR], w, ",")
      for (c = 1; c <= 10; c++) {
        exact = (c <= 3 || c >= 7)
        if (exact ? w[c] != $c : !close_enough(w[c], $c)) {
          printf "row %d column %d: x86 %s, ARM %s\n", FNR - 1, c, w[c], $c; bad++
          if (bad > 5) exit 1
        }
      }
    }
    END { if (got != n - 1) { printf "ARM trace has %d rows, x86 %d\n", got, n - 1; exit 1 } exit bad > 0 }
  ' "$1" "$2"
}

# A pty pair on the host with the simulated arm (sim's Java twin of the firmware) on its far end.
start_arm() {
  socat "pty,raw,echo=0,link=$work/arm" "pty,raw,echo=0,link=$work/client" 2>"$work/socat.log" &
  pids+=($!)
  for _ in $(seq 100); do [ -e "$work/arm" ] && [ -e "$work/client" ] && break; sleep 0.05; done
  [ -e "$work/client" ] || { cat "$work/socat.log" >&2; die "socat made no pty pair"; }
  java -jar "$sim_jar" --port "$work/arm" --quiet >"$work/arm.log" 2>&1 &
  pids+=($!)
  sleep 0.5
}

qemu_of() {
  case $1 in
    arm64) echo qemu-aarch64-static ;;
    armhf) echo qemu-arm-static ;;
    *) die "PI_ARCHES: arm64 or armhf, not $1" ;;
  esac
}
triplet_of() {
  case $1 in
    arm64) echo aarch64-linux-gnu ;;
    armhf) echo arm-linux-gnueabihf ;;
  esac
}

# Builds the root when absent or of another recipe; prints nothing on reuse.
ensure_root() {
  local arch=$1 root=$2 triplet
  triplet=$(triplet_of "$arch")
  if [ -f "$root/.pi-check-recipe" ] && [ "$(cat "$root/.pi-check-recipe")" = "$recipe" ]; then
    say "$arch: reusing the root in $root"
    return
  fi
  say "$arch: building a Debian 12 root in $root (mmdebstrap --variant=extract, about 1 minute, 700-800 MB)"
  rm -rf "$root.tmp" "$root"
  mmdebstrap --quiet --arch="$arch" --variant=extract --include="$packages" bookworm "$root.tmp" \
    "deb $mirror bookworm main" "deb $mirror bookworm-updates main" "deb $security bookworm-security main" \
    </dev/null || die "mmdebstrap failed for $arch"
  # What the extract variant's skipped maintainer scripts (update-alternatives) would have linked.
  for lib in blas/libblas.so.3 lapack/liblapack.so.3; do
    [ -e "$root.tmp/usr/lib/$triplet/$lib" ] || die "$arch root lacks /usr/lib/$triplet/$lib"
    ln -sfn "$lib" "$root.tmp/usr/lib/$triplet/$(basename "$lib")"
  done
  echo "$recipe" >"$root.tmp/.pi-check-recipe"
  mv "$root.tmp" "$root"
}

check_arch() {
  local arch=$1 root=$cache/pi-root-$arch qemu jvm t0 t
  qemu=$(qemu_of "$arch")
  command -v "$qemu" >/dev/null || die "$qemu is missing (qemu-user-static; make deps installs it)"
  mkdir -p "$cache"
  t0=$(now_ms)
  exec 9>"$cache/pi-root-$arch.lock"
  flock 9
  ensure_root "$arch" "$root"
  say "$arch: root ready in $(( $(now_ms) - t0 )) ms"

  cp "$(command -v "$qemu")" "$root/usr/bin/$qemu"
  rm -rf "$root/usr/share/glovearm-client" "$root/tmp/pi-check"
  dpkg -x "$deb" "$root"
  mkdir -p "$root/tmp/pi-check/tmp"
  for v in "${videos[@]}"; do cp "test-videos/$v.avi" "$root/tmp/pi-check/"; done
  jvm=$(ls -d "$root"/usr/lib/jvm/java-17-openjdk-*/bin/java | head -1)
  jvm=${jvm#"$root"}
  local -a opts launch arm_java
  read -r -a opts <<<"$(service_java_opts "$root")"
  read -r -a launch <<<"$(launcher_opts "$root")"
  # jSerialComm unpacks its native library into java.io.tmpdir.
  arm_java=(chroot "$root" "/usr/bin/$qemu" "$jvm" "${opts[@]}" -Djava.io.tmpdir=/tmp/pi-check/tmp "${launch[@]}")

  t=$(now_ms)
  "${arm_java[@]}" --version >"$work/$arch.version" 2>&1 || { cat "$work/$arch.version" >&2; die "$arch: --version failed"; }
  say "$arch: --version in $(( $(now_ms) - t )) ms: $(head -1 "$work/$arch.version")"

  # The serial port: the host pty whose far end is the simulated arm. A pty opens only through its
  # own devpts, so that one directory is bind-mounted into the root, in a mount namespace of this
  # command alone (unshare): nothing stays mounted, nothing else is needed.
  start_arm
  local pts
  pts=$(readlink -f "$work/client")
  t=$(now_ms)
  local doctor=(unshare --mount sh -c 'root=$1; shift; mount --bind /dev/pts "$root/dev/pts" && exec "$@"' sh "$root"
    "${arm_java[@]}" doctor --config /dev/null --video "/tmp/pi-check/${videos[0]}.avi" --serial "$pts")
  # doctor waits 5 s for the banner; an emulated JVM on a loaded machine can miss it once.
  if ! "${doctor[@]}" >"$work/$arch.doctor" 2>&1 && grep -q 'did not answer with the glovearm banner' "$work/$arch.doctor"; then
    say "$arch: doctor saw no banner within its 5 s under emulation; once more"
    "${doctor[@]}" >"$work/$arch.doctor" 2>&1 || true
  fi
  if grep -q '^FAIL' "$work/$arch.doctor"; then
    cat "$work/$arch.doctor" >&2
    echo "pi-check: the simulated arm's log:" >&2
    cat "$work/arm.log" >&2
    die "$arch: doctor --video --serial failed"
  fi
  grep -q '^ok .*video /tmp/pi-check/' "$work/$arch.doctor" || { cat "$work/$arch.doctor" >&2; die "$arch: doctor did not open the video"; }
  grep -q "^ok .*firmware answers" "$work/$arch.doctor" || { cat "$work/$arch.doctor" >&2; die "$arch: doctor found no firmware banner on $pts"; }
  say "$arch: doctor --video --serial in $(( $(now_ms) - t )) ms: $(grep -o 'firmware answers.*' "$work/$arch.doctor") (jSerialComm's ARM native loaded)"

  for v in "${videos[@]}"; do
    t=$(now_ms)
    "${arm_java[@]}" run --config /dev/null --video "/tmp/pi-check/$v.avi" --fast --warmup-frames 0 --quiet \
      --trace "/tmp/pi-check/$v.csv" >"$work/$v.$arch.log" 2>&1 \
      || { cat "$work/$v.$arch.log" >&2; die "$arch: replay of $v failed"; }
    compare_traces "$work/$v.x86.csv" "$root/tmp/pi-check/$v.csv" >"$work/$v.$arch.diff" \
      || { cat "$work/$v.$arch.diff" >&2; die "$arch: trace of $v differs from x86"; }
    say "$arch: replay of $v ($(( $(wc -l <"$work/$v.x86.csv") - 1 )) frames) in $(( $(now_ms) - t )) ms, trace equal to x86"
  done
  rm -rf "$root/tmp/pi-check"
  flock -u 9
  say "$arch: passed in $(( $(now_ms) - t0 )) ms"
}

start=$(now_ms)
for arch in $arches; do
  check_arch "$arch"
done
say "passed (${arches}) in $(( $(now_ms) - start )) ms"
