#!/usr/bin/env bash
# The server benchmark side by side with Mosquitto (docs/benchmarks.md, "Server").
# Builds the server's test classes, then runs org.glovearm.server.LoadGenerator, which starts the
# glovearm server (its own JVM) and Debian's mosquitto on 127.0.0.1 in turn, at each point. Arguments
# go to the generator, e.g.
#   scripts/bench-server.sh --points 1x500,10x100,1x1000 --seconds 15 \
#     --targets glovearm,glovearm-tls,mosquitto,mosquitto-tls
# The TLS targets (glovearm-tls, mosquitto-tls) share one EC P-256 self-signed certificate made
# here with openssl: PEM for Mosquitto's listener (certfile/keyfile, tls_version tlsv1.3), the same
# key and certificate as PKCS#12 for the glovearm server (--tls-keystore); every client trusts
# exactly that certificate and speaks TLS 1.3.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
cp_file=server/target/bench-classpath.txt
mvn -B -q -pl server -am test-compile dependency:build-classpath \
  -Dmdep.outputFile="$here/$cp_file" -Dmdep.includeScope=test >/dev/null
tls_dir=$(mktemp -d /tmp/glovearm-bench-tls.XXXXXX)
trap 'rm -rf "$tls_dir"' EXIT
openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 30 \
  -subj /CN=localhost -addext subjectAltName=IP:127.0.0.1,DNS:localhost \
  -keyout "$tls_dir/key.pem" -out "$tls_dir/cert.pem" 2>/dev/null
head -c 18 /dev/urandom | base64 > "$tls_dir/password"
openssl pkcs12 -export -name glovearm -in "$tls_dir/cert.pem" -inkey "$tls_dir/key.pem" \
  -out "$tls_dir/server.p12" -passout "file:$tls_dir/password"
# Mosquitto started as root drops to its own user, which must read the (throw-away) key.
chmod 755 "$tls_dir"; chmod 644 "$tls_dir"/*
java -cp "server/target/test-classes:server/target/classes:common-protocol/target/classes:$(cat "$cp_file")" \
  org.glovearm.server.LoadGenerator --tls-dir "$tls_dir" "$@"
