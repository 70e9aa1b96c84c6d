# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the scripts that run mains of the client's test tree: compiles the client and the
# modules it needs (no install into ~/.m2) and sets $cp to the client's test class path. One
# reactor build, so the project's own modules resolve to their freshly compiled classes.
cpfile=$(mktemp)
trap 'rm -f "$cpfile"' EXIT
mvn -B -q --no-transfer-progress -pl client -am test-compile dependency:build-classpath \
  -Dmdep.includeScope=test -Dmdep.outputFile="$cpfile" >/dev/null
cp="client/target/test-classes:client/target/classes:$(cat "$cpfile")"
