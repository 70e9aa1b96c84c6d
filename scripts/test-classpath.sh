# Sourced by the scripts that run mains of the client's test tree: compiles the client and the
# modules it needs (no install into ~/.m2), then sets $cp to the client's test class path with the
# reactor modules' freshly built classes first.
mvn -B -q --no-transfer-progress -pl client -am test-compile
cpfile=$(mktemp)
trap 'rm -f "$cpfile"' EXIT
mvn -B -q --no-transfer-progress -pl client dependency:build-classpath -Dmdep.includeScope=test \
  -Dmdep.outputFile="$cpfile" >/dev/null
# Drop the project's own artifacts from that list: the classes just compiled stand in for them.
deps=$(tr ':' '\n' <"$cpfile" | grep -v '/org/glovearm/' | paste -sd: -)
cp="client/target/test-classes:client/target/classes:sim/target/classes:server/target/classes"
cp="$cp:common-protocol/target/classes:$deps"
