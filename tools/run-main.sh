#!/usr/bin/env bash
# The README's main command: set-up, build, then the paper comparison on the in-process bus
# (RC, SMC, HTI x scenario1, scenario2), its plots and its report, into out/compare/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/bootstrap.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
out="${1:-out/compare}"
./build/default/hil/vsv-sil compare --out "$out"
.venv/bin/python tools/plot_compare.py "$out"
.venv/bin/python tools/report_compare.py "$out"
echo "main: results in $out (compare.json, *.png, report.md)"
