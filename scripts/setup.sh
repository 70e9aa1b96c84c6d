#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what glovearm needs on Debian 12 / Raspberry Pi OS, idempotently:
#  1. the Debian packages listed in scripts/debian-packages.txt (apt-get, only when missing);
#  2. Debian's OpenCV jar into the local Maven repository (MAVEN_REPO_LOCAL, default ~/.m2/repository)
#     as org.opencv:opencv:4.6.0, because Debian's /usr/share/maven-repo carries only its pom.
# The build's other dependencies come from Maven Central when mvn first runs.
# Run by `make deps`, which `make test` and `make demo` call first.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

mapfile -t wanted < <(grep -v '^\s*#' scripts/debian-packages.txt | tr -s ' \t' '\n' | grep -v '^$')
missing=()
for pkg in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: Debian packages present"
fi

opencv_jar=/usr/share/java/opencv-460.jar
repo="${MAVEN_REPO_LOCAL:-$HOME/.m2/repository}"
if [ ! -f "$repo/org/opencv/opencv/4.6.0/opencv-4.6.0.jar" ] \
   || ! cmp -s "$opencv_jar" "$repo/org/opencv/opencv/4.6.0/opencv-4.6.0.jar"; then
  echo "setup: installing $opencv_jar into $repo as org.opencv:opencv:4.6.0"
  mvn -B -q -Dmaven.repo.local="$repo" org.apache.maven.plugins:maven-install-plugin:3.1.3:install-file \
    -Dfile="$opencv_jar" -DgroupId=org.opencv -DartifactId=opencv -Dversion=4.6.0 -Dpackaging=jar
fi
echo "setup: done"
