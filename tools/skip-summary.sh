#!/usr/bin/env bash
# After ctest: one line per reason a test was skipped, with its count, from CTest's log of the
# run (Testing/Temporary/LastTest.log), so that `make test` says why anything did not run.
# The reason is the line GoogleTest prints after "file:line: Skipped". Usage: tools/skip-summary.sh BUILD_DIR
set -euo pipefail
log=$1/Testing/Temporary/LastTest.log
[ -f "$log" ] || { echo "skip summary: no $log"; exit 0; }
awk '
  /: Skipped$/ { getline reason; if (reason == "") reason = "(no reason given)"; count[reason]++; total++ }
  END {
    if (total == 0) { print "== Skipped tests: none"; exit }
    printf "== Skipped tests: %d, by reason\n", total
    for (r in count) printf "  %5d  %s\n", count[r], r
  }' "$log"
