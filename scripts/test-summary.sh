#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the Maven build given as arguments (`make test`: mvn install) with its full output in
# build/make-test.log, and prints instead what a person reads: each module's test counts from
# Surefire's and Failsafe's reports, the reason of every skipped test, and for a failure Maven's
# error lines and the failed tests' own output. The last line is "N passed, N failed".
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mkdir -p build
log=build/make-test.log
started=$(date +%s)
echo "test: running $* (full output: $log)"
rm -rf -- */target/surefire-reports */target/failsafe-reports # only this run's reports are counted
# Tests' own output goes to target/*-reports/*-output.txt, shown below for the ones that failed.
"$@" -Dmaven.test.redirectTestOutputToFile=true >"$log" 2>&1
status=$?

attr() { # attr NAME < a <testsuite ...> line: the attribute's value
  sed -n "s/.* $1=\"\([^\"]*\)\".*/\1/p"
}

total_pass=0 total_fail=0 total_skip=0
skips=()
failed_suites=()
for module in $(sed -n 's|.*<module>\(.*\)</module>.*|\1|p' pom.xml); do
  for kind in surefire failsafe; do
    reports="$module/target/$kind-reports"
    [ -d "$reports" ] || continue
    tests=0 fails=0 skipped=0
    for xml in "$reports"/TEST-*.xml; do
      [ -e "$xml" ] || continue
      head=$(grep -m1 -o '<testsuite [^>]*>' "$xml")
      t=$(attr tests <<<"$head"); f=$(attr failures <<<"$head"); e=$(attr errors <<<"$head"); s=$(attr skipped <<<"$head")
      tests=$((tests + t)); fails=$((fails + f + e)); skipped=$((skipped + s))
      suite=$(attr name <<<"$head")
      if [ $((f + e)) -gt 0 ]; then failed_suites+=("$reports/$suite"); fi
      while IFS= read -r why; do
        skips+=("  skipped in ${suite##*.}: ${why:-no reason given}")
      done < <(grep -o '<skipped[^>]*>' "$xml" | sed -n 's/.*message="\([^"]*\)".*/\1/p; /message=/!s/.*//p')
    done
    [ "$tests" -gt 0 ] || continue
    passed=$((tests - fails - skipped))
    label=$([ "$kind" = surefire ] && echo "unit tests" || echo "package tests")
    printf 'test: %-16s %-13s %4d passed, %d failed, %d skipped\n' "$module" "$label" "$passed" "$fails" "$skipped"
    total_pass=$((total_pass + passed)); total_fail=$((total_fail + fails)); total_skip=$((total_skip + skipped))
  done
done
for s in "${skips[@]}"; do echo "test:$s" | sed 's/&quot;/"/g; s/&apos;/'"'"'/g; s/&lt;/</g; s/&gt;/>/g; s/&amp;/\&/g'; done

if [ "$status" -ne 0 ]; then
  echo "test: FAILED (exit status $status). Maven's errors:"
  grep -E '^\[(ERROR|WARNING)\] ' "$log" | grep -v -E 'To see the full stack trace|Re-run Maven|For more information|Help 1|^\[ERROR\] *$|-> \[Help' | head -80
  for suite in "${failed_suites[@]}"; do
    if [ -s "$suite.txt" ]; then
      echo "test: ${suite##*/}'s failures (first 40 lines of $suite.txt):"
      head -n 40 "$suite.txt"
    fi
    out="$suite-output.txt"
    if [ -s "$out" ]; then
      echo "test: the output of ${suite##*/} (last 60 lines of $out):"
      tail -n 60 "$out"
    fi
  done
  [ "$total_fail" -gt 0 ] || total_fail=1 # a build that failed outside the tests still fails
fi
echo "test: $((total_skip)) skipped, in $(( $(date +%s) - started )) s"
echo "$total_pass passed, $total_fail failed"
exit "$status"
