#!/usr/bin/env bash
# The regime gate of `make test` (issue 15): how many cases of every property hit each regime
# that properties/README.md lists for it, per scalar type, from the records the property
# runs leave in BUILD_DIR/property-records (support/check.hpp, write_record; CTest sets
# ROT_PROPERTY_RECORDS). CTest hides the output of passing tests, so this is where the
# distribution is seen.
#
# The README's regime table is the one list: one row per suite and group of laws with the
# regimes (RC_TAG / RC_CLASSIFY labels) they must hit. One line per suite x regime is printed,
# with per scalar the fewest and most cases of the suite's laws that list it ("4-12"; one
# number when they agree). Exit status 1 when a listed regime has 0 cases in some law and scalar, when a
# listed law left no record in a scalar its suite ran in, or when a property with regime tags
# is missing from the table; tags a law has beyond its row (Euler sequences, Shepperd pivots)
# are counted on one line per suite and not gated.
#
# Usage: tools/show-regimes.sh BUILD_DIR [README]
set -euo pipefail
build=${1:?usage: tools/show-regimes.sh BUILD_DIR [README]}
readme=${2:-$(dirname "$0")/../properties/README.md}
records=$build/property-records
shopt -s nullglob
files=("$records"/*.tsv)
if [ ${#files[@]} -eq 0 ]; then
  echo "show-regimes: no property records in $records (run ctest -L property first)" >&2
  exit 1
fi
echo "== Regimes hit per property suite and scalar (cases: fewest-most over the laws that list the regime; RC_PARAMS='${RC_PARAMS:-}') =="
awk -v README="$readme" '
function trim(s) { sub(/^[ \t]+/, "", s); sub(/[ \t]+$/, "", s); return s }
BEGIN {
  FS = "\t"
  nscal = split("float double long_double cpp_bin_float_50 mpfr_256", scal, " ")
  # The README table between the markers: | Suite | law, law | regime; regime |
  inside = 0; nrows = 0
  while ((getline line < README) > 0) {
    if (line ~ /<!-- regimes:begin/) { inside = 1; continue }
    if (line ~ /<!-- regimes:end/) { inside = 0; continue }
    if (!inside || line !~ /^\|/ || line ~ /^\|[ -]*\|/ || line ~ /^\| *Suite *\|/) continue
    n = split(line, cell, "|")
    if (n < 5) continue
    ++nrows
    rsuite[nrows] = trim(cell[2])
    nl = split(cell[3], lw, ",")
    rnl[nrows] = 0
    for (i = 1; i <= nl; ++i) { l = trim(lw[i]); gsub(/`/, "", l); if (l != "") { rlaw[nrows, ++rnl[nrows]] = l; listed[rsuite[nrows] "." l] = 1 } }
    ng = split(cell[4], rg, ";")
    rng[nrows] = 0
    for (i = 1; i <= ng; ++i) { g = trim(rg[i]); gsub(/`/, "", g); if (g != "" && g != "-") { rreg[nrows, ++rng[nrows]] = g; listedreg[rsuite[nrows] "." g] = 1 } }
  }
  if (nrows == 0) { print "show-regimes: no regime table between <!-- regimes:begin --> and <!-- regimes:end --> in " README > "/dev/stderr"; exit 1 }
}
FNR == 1 { id = ""; suite = ""; sc = ""; law = "" }
$1 == "id" {
  id = $2
  slash = index(id, "/"); dot = index(id, ".")
  suite = substr(id, 1, slash - 1); sc = substr(id, slash + 1, dot - slash - 1); law = substr(id, dot + 1)
  ran[suite, sc] = 1; have[suite "." law, sc] = 1; tagged[suite "." law] += 0
}
$1 == "regime" {
  cnt[suite "." law, sc, $2] = $3 + 0; tagged[suite "." law] = 1
  if (!((suite "." $2) in listedreg)) { extra[suite, $2] += $3; if (!((suite, $2) in seenextra)) { seenextra[suite, $2] = 1; extras[suite] = extras[suite] "|" $2 } }
}
END {
  if (nrows == 0) exit 1
  bad = 0
  # One line per suite x regime: the laws of every row of the suite that list the regime.
  nkeys = 0
  for (r = 1; r <= nrows; ++r)
    for (g = 1; g <= rng[r]; ++g) {
      k = rsuite[r] SUBSEP rreg[r, g]
      if (!(k in nlaws)) { keys[++nkeys] = k; nlaws[k] = 0 }
      for (l = 1; l <= rnl[r]; ++l) klaw[k, ++nlaws[k]] = rlaw[r, l]
    }
  for (i = 1; i <= nkeys; ++i) {
    split(keys[i], part, SUBSEP); s = part[1]; reg = part[2]
    out = sprintf("  %-17s %-30s", s, reg)
    zero = ""
    for (kk = 1; kk <= nscal; ++kk) {
      c = scal[kk]
      if (!((s, c) in ran)) continue
      lo = -1; hi = 0
      for (l = 1; l <= nlaws[keys[i]]; ++l) {
        key = s "." klaw[keys[i], l]
        v = ((key, c, reg) in cnt) ? cnt[key, c, reg] : 0
        if (!((key, c) in have)) zero = zero " " klaw[keys[i], l] "[" c ": no record]"
        else if (v == 0) zero = zero " " klaw[keys[i], l] "[" c "]"
        if (lo < 0 || v < lo) lo = v
        if (v > hi) hi = v
      }
      out = out sprintf(" %s %s", c, lo == hi ? lo "" : lo "-" hi)
    }
    if (zero != "") { out = out "   <- 0 cases:" zero; bad = 1 }
    print out
  }
  # Tags beyond the table, one line per suite, cases summed over laws and scalars (not gated).
  for (r = 1; r <= nrows; ++r) {
    s = rsuite[r]
    if ((s in extras) && !(s in shown)) {
      shown[s] = 1
      n = split(substr(extras[s], 2), ex, "|")
      line = sprintf("  %-17s also tagged (not gated; all laws and scalars):", s)
      for (j = 1; j <= n; ++j) line = line sprintf(" %s %d%s", ex[j], extra[s, ex[j]], j < n ? "," : "")
      print line
    }
  }
  for (key in tagged)
    if (tagged[key] == 1 && !(key in listed)) { print "  " key ": has regime tags but no row in the README regime table" ; bad = 1 }
  if (bad) { print "show-regimes: FAILED: a regime listed in properties/README.md was not generated (see <- above)"; exit 1 }
  print "show-regimes: every listed regime was hit in every law and scalar that ran"
}
' "${files[@]}"
