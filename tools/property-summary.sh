#!/usr/bin/env bash
# The summary of a property run (make properties-thorough) as JSON, from the records the
# property tests leave in BUILD_DIR/property-records (support/check.hpp, write_record): the
# seed, per RapidCheck property its verdict, cases, seconds and cases per regime, and totals.
# Written to OUT.tmp and renamed to OUT, so a reader never sees half a file.
#
# Usage: tools/property-summary.sh BUILD_DIR OUT SEED RC_PARAMS CTEST_STATUS STARTED_UTC WALL_SECONDS
#
# Schema ("rotcheck-property-summary/1"):
#   schema        "rotcheck-property-summary/1"
#   git_revision  `git describe --always --dirty` of the tree
#   seed          RapidCheck's seed, a decimal string (a uint64 does not fit a JSON double)
#   rc_params     the RC_PARAMS every property ran with
#   started_utc   ISO 8601, when ctest started;  wall_seconds: ctest's wall time
#   ctest_status  ctest's exit status (0: every test, properties and the rest of -L property, passed)
#   totals        {properties, passed, failed, did_not_finish, cases, seconds}
#                 (falsified-as-expected counter-examples count as passed)
#   tests[]       one per RapidCheck property run, sorted by id:
#                 {id "Suite/scalar.law", suite, scalar, law,
#                  verdict: "passed" | "failed" | "falsified as expected" | "not falsified" | "did not finish",
#                  passed: bool, cases: successful cases run, seconds: RapidCheck's time,
#                  regimes: {label: cases}}
set -euo pipefail
[ $# -eq 7 ] || { sed -n '7p' "$0" >&2; exit 2; }
build=$1 out=$2 seed=$3 params=$4 status=$5 started=$6 wall=$7
rev=$(git -C "$(dirname "$0")/.." describe --always --dirty 2>/dev/null || echo unknown)
shopt -s nullglob
files=("$build"/property-records/*.tsv)
[ ${#files[@]} -gt 0 ] || { echo "property-summary: no records in $build/property-records" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
printf '%s\n' "${files[@]}" | LC_ALL=C sort | xargs awk -v REV="$rev" -v SEED="$seed" -v PARAMS="$params" -v STATUS="$status" \
    -v STARTED="$started" -v WALL="$wall" '
function js(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s); gsub(/\t/, "\\t", s); return "\"" s "\"" }
BEGIN { FS = "\t"; n = 0 }
FNR == 1 { if (n > 0) flush(); ++n; id = ""; verdict = ""; cases = 0; secs = 0; regs = "" }
$1 == "id" { id = $2 }
$1 == "verdict" { verdict = $2 }
$1 == "cases" { cases = $2 + 0 }
$1 == "seconds" { secs = $2 + 0 }
$1 == "regime" { regs = regs (regs == "" ? "" : ", ") js($2) ": " ($3 + 0) }
function flush(   slash, dot, ok) {
  slash = index(id, "/"); dot = index(id, ".")
  ok = (verdict == "passed" || verdict == "falsified as expected")
  tests = tests (tests == "" ? "" : ",\n") sprintf("    {\"id\": %s, \"suite\": %s, \"scalar\": %s, \"law\": %s, \"verdict\": %s, \"passed\": %s, \"cases\": %d, \"seconds\": %.3f, \"regimes\": {%s}}",
    js(id), js(substr(id, 1, slash - 1)), js(substr(id, slash + 1, dot - slash - 1)), js(substr(id, dot + 1)), js(verdict), ok ? "true" : "false", cases, secs, regs)
  ++total; if (ok) ++npass; else if (verdict == "did not finish") ++ndnf; else ++nfail
  tcases += cases; tsecs += secs
}
END {
  if (n > 0) flush()
  printf "{\n  \"schema\": \"rotcheck-property-summary/1\",\n  \"git_revision\": %s,\n  \"seed\": %s,\n  \"rc_params\": %s,\n", js(REV), js(SEED), js(PARAMS)
  printf "  \"started_utc\": %s,\n  \"wall_seconds\": %d,\n  \"ctest_status\": %d,\n", js(STARTED), WALL + 0, STATUS + 0
  printf "  \"totals\": {\"properties\": %d, \"passed\": %d, \"failed\": %d, \"did_not_finish\": %d, \"cases\": %d, \"seconds\": %.1f},\n", total, npass, nfail, ndnf, tcases, tsecs
  printf "  \"tests\": [\n%s\n  ]\n}\n", tests
}' > "$out.tmp"
mv "$out.tmp" "$out"
echo "property-summary: $out ($(grep -c '"id":' "$out") properties)"
