#!/bin/sh
# The report gate sees a 1.5x change of a drift constant (issue 15 part 4).
#   `rotcheck study drift --preset gate` (the gate's sample in quick_pipeline.sh), a baseline
#   made from it, then --check-baseline on that run unchanged (passes), and on copies whose
#   drift_fits.csv has one fitted constant doctored: c_sqrtN x1.5 and /1.5 and the exponent
#   x1.5 (each must fail, naming the figure with the baseline and the doctored value side by
#   side), and c_sqrtN x1.2 (inside the 25 % margin: passes).
# usage: drift_gate_test.sh ROTCHECK WORKDIR
set -u
R=$1 W=$2
rm -rf "$W" && mkdir -p "$W/run" || exit 1
"$R" study drift --preset gate --no-progress --out "$W/run" >/dev/null || { echo "FAIL: study drift --preset gate"; exit 1; }
"$R" report --in "$W/run" --out "$W/report-base" --update-baseline --baseline "$W/baseline.json" >/dev/null 2>&1 ||
  { echo "FAIL: report --update-baseline"; exit 1; }
ROW='^drift,double,quaternion,exact:1,small:0.1,angle_u,'
grep -q "$ROW" "$W/run/drift_fits.csv" || { echo "FAIL: no double quaternion exact:1 angle_u row in drift_fits.csv"; exit 1; }
status=0

# check NAME: the gate on $W/NAME; prints its output to $W/NAME.out, returns its exit status
check() {
  "$R" report --in "$W/$1" --out "$W/report-$1" --check-baseline --baseline "$W/baseline.json" >"$W/$1.out" 2>&1
}

# doctor NAME COLUMN FACTOR: a copy of the run with that drift_fits.csv column of the row scaled
doctor() {
  mkdir -p "$W/$1" && cp "$W/run/drift.csv" "$W/run/drift.json" "$W/$1/" || exit 1
  awk -F, -v OFS=, -v col="$2" -v f="$3" -v row="$ROW" \
    '$0 ~ row { $col = sprintf("%.17g", $col * f) } { print }' "$W/run/drift_fits.csv" > "$W/$1/drift_fits.csv" || exit 1
}

check run || { echo "FAIL: the unchanged run does not pass its own baseline:"; cat "$W/run.out"; status=1; }

# column 8 = exponent, 11 = c_sqrtN (studies/API.md)
for spec in "c-up 11 1.5 c_sqrtN" "c-down 11 0.6666666666666666 c_sqrtN" "exp-up 8 1.5 exponent"; do
  set -- $spec
  doctor "$1" "$2" "$3"
  base=$(awk -F, -v row="$ROW" -v col="$2" '$0 ~ row { printf "%.4g", $col }' "$W/run/drift_fits.csv")
  now=$(awk -F, -v row="$ROW" -v col="$2" '$0 ~ row { printf "%.4g", $col }' "$W/$1/drift_fits.csv")
  key="drift.$4/double/quaternion/exact:1/small:0.1/angle_u"
  if check "$1"; then
    echo "FAIL: $4 x$3 passed the gate"; cat "$W/$1.out"; status=1
  elif ! grep -F "$key: baseline $base, now $now" "$W/$1.out"; then
    echo "FAIL: $4 x$3 failed without naming $key with baseline $base and now $now side by side:"; cat "$W/$1.out"; status=1
  fi
done

doctor c-small 11 1.2
check c-small || { echo "FAIL: c_sqrtN x1.2 (inside the 25 % margin) failed the gate:"; cat "$W/c-small.out"; status=1; }
[ $status -eq 0 ] && echo "PASS: the gate fails on a 1.5x change of a drift constant (c_sqrtN up or down, exponent) and passes the unchanged run and a 1.2x change"
exit $status
