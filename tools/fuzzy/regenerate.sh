#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the golden tables the Java fuzzy tests read, with scikit-fuzzy as the oracle.
# Needs Python 3 and: pip install -r tools/fuzzy/requirements.txt. Takes 20..30 minutes on one
# core: scikit-fuzzy spends ~50 ms on each grid point.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
golden="$root/client/src/test/resources/org/glovearm/client/control/fuzzy"
python3 "$root/tools/fuzzy/fcl_oracle.py" "$root/client/src/main/resources/org/glovearm/client/control/default.fcl" \
  "$golden/default-golden.csv" --steps 101
python3 "$root/tools/fuzzy/fcl_oracle.py" "$golden/coupled.fcl" "$golden/coupled-golden.csv" --steps 81
echo "regenerate: wrote $golden/default-golden.csv and coupled-golden.csv"
# The pictures of docs/fuzzy.md.
python3 "$root/tools/fuzzy/plot_fcl.py" "$root/client/src/main/resources/org/glovearm/client/control/default.fcl" \
  "$root/docs/fuzzy" --surface base
python3 "$root/tools/fuzzy/plot_fcl.py" "$golden/coupled.fcl" "$root/docs/fuzzy" --surface base --surface shoulder
echo "regenerate: wrote the PNGs under $root/docs/fuzzy"
