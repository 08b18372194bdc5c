#!/bin/sh
# The report of the quick studies, as `make test` checks it (label report):
#   quick studies -> rotcheck report --check-baseline -> the page opened in headless Chromium.
# The drift study runs its `gate` preset (10^5 steps, double, 8 seeds; ~5.5 s CPU, 2.8 s on
# two idle cores, against 0.1 s for the quick preset's 2000 steps): long enough that the gate
# sees a 1.5x change of a fitted drift constant (studies/drift/README.md).
# usage: quick_pipeline.sh ROTCHECK REPORT_TEST_BINARY BASELINE WORKDIR
# Exit 77 (CTest: skipped) while a stage it needs does not exist yet; otherwise the exit
# status of the gate, or 1 when a stage fails.
set -u
R=$1 T=$2 BASE=$3 W=$4
for s in drift accuracy; do
  "$R" study "$s" --help >/dev/null 2>&1 || { echo "SKIP: rotcheck has no 'study $s' yet"; exit 77; }
done
[ -f "$BASE" ] || { echo "SKIP: no baseline $BASE yet (make one: rotcheck report --update-baseline)"; exit 77; }
rm -rf "$W" && mkdir -p "$W/studies" || exit 1
src_mocap=$(cd "$(dirname "$0")/../../data/mocap" && pwd)
"$R" study drift --preset gate --out "$W/studies" || { echo "FAIL: study drift --preset gate"; exit 1; }
"$R" study accuracy --preset quick --out "$W/studies" || { echo "FAIL: study accuracy --preset quick"; exit 1; }
if "$R" study lecture --help >/dev/null 2>&1; then
  "$R" study lecture --out "$W/studies" || { echo "FAIL: study lecture"; exit 1; }
fi
if "$R" study blend --help >/dev/null 2>&1; then
  # The character-animation study (one pair, one weight: ~1 s) on the CMU clips of data/mocap.
  "$R" study blend --pairs 131_01+131_02 --weights 0.5 --out "$W/studies" >/dev/null ||
    { echo "FAIL: study blend (the CMU clips are in data/mocap)"; exit 1; }
fi
if "$R" study resample --help >/dev/null 2>&1; then
  # The resampling study (one clip, k = 4 and 16: ~0.5 s) on the CMU clips of data/mocap.
  "$R" study resample --clips "$src_mocap/131_01.bvh" --keep-every 4,16 --out "$W/studies" >/dev/null ||
    { echo "FAIL: study resample (the CMU clips are in data/mocap)"; exit 1; }
fi
if "$R" opcount --help >/dev/null 2>&1; then
  "$R" opcount --json > "$W/studies/opcount.json.tmp" && mv "$W/studies/opcount.json.tmp" "$W/studies/opcount.json" ||
    { echo "FAIL: opcount --json"; exit 1; }
fi
# The recorded runs `make report` shows beside its own (Reynolds 2020 reproduced, the long drift
# sweep, the ecosystem peers of make peers), copied the same way, so that their sections are checked in the page too.
src=$(cd "$(dirname "$0")/../.." && pwd)
for f in reynolds.json reynolds.csv reynolds_compare.csv; do
  cp "$src/studies/reynolds/last-run/$f" "$W/studies/" || { echo "FAIL: studies/reynolds/last-run/$f is missing"; exit 1; }
done
cp -r "$src/studies/drift/last-run/drift-sweep" "$W/studies/drift-sweep" || { echo "FAIL: studies/drift/last-run/drift-sweep is missing"; exit 1; }
cp "$src/properties/peers/last-run/peers.json" "$W/studies/peers-ecosystem.json" || { echo "FAIL: properties/peers/last-run/peers.json is missing"; exit 1; }
if "$R" prove --help >/dev/null 2>&1; then
  # The claim ledger, after every study it reads; prove exits 1 when a verdict is unexpected, which the page then shows.
  # An empty output (no property executables built) is not installed: the page then says
  # claims.json is missing rather than invalid.
  "$R" prove --all --json --cases 20 --evidence "$W/studies" > "$W/studies/claims.json.tmp"
  if [ -s "$W/studies/claims.json.tmp" ]; then
    mv "$W/studies/claims.json.tmp" "$W/studies/claims.json" || { echo "FAIL: prove --all --json"; exit 1; }
  else
    rm -f "$W/studies/claims.json.tmp"; echo "NOTE: rotcheck prove wrote nothing (are the property executables built?)"
  fi
fi
"$R" report --in "$W/studies" --out "$W/report" --check-baseline --baseline "$BASE"
gate=$?
ROT_REPORT_CHECK_DIR="$W/report" "$T" --gtest_filter=ReaderView.QuickStudiesReport || { echo "FAIL: the page, as Chromium shows it"; exit 1; }
exit $gate
