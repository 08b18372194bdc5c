#!/bin/sh
# `rotcheck report` on a study folder with a truncated drift.csv, no accuracy.csv and a
# lecture.json of another schema: each is named on stderr, the page is still written and
# names them too, and the exit status is 0 (bad input is reported, not fatal).
# usage: cli_bad_input.sh ROTCHECK FIXTURE_DIR WORKDIR
set -u
R=$1 F=$2 W=$3
rm -rf "$W" && mkdir -p "$W/in" && cp "$F"/* "$W/in/" || exit 1
head -c -30 "$F/drift.csv" > "$W/in/drift.csv"
rm "$W/in/accuracy.csv"
sed 's/"schema_version": 1/"schema_version": 7/' "$F/lecture.json" > "$W/in/lecture.json"
"$R" report --in "$W/in" --out "$W/out" 2> "$W/stderr.txt" || { echo "FAIL: exit status $?"; cat "$W/stderr.txt"; exit 1; }
fail=0
for pattern in "error: drift.csv: line 1081" "error: accuracy.csv: not found" "error: lecture.json: declares schema_version 7"; do
  grep -q "$pattern" "$W/stderr.txt" || { echo "FAIL: stderr lacks '$pattern'"; fail=1; }
done
for pattern in "<b>drift.csv</b>: line 1081" "<b>accuracy.csv</b>: not found" "<b>lecture.json</b>: declares schema_version 7"; do
  grep -q "$pattern" "$W/out/index.html" || { echo "FAIL: index.html lacks '$pattern'"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok: each bad input named on stderr and in the page"
cat "$W/stderr.txt"
exit $fail
