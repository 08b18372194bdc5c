#!/usr/bin/env bash
# Prints the special-regime classification (RC_CLASSIFY/RC_TAG) of the conversion and SLERP
# properties in double, so that `make test` shows which regimes the quick profile hit
# (CTest hides the output of passing tests). Usage: tools/show-regimes.sh BUILD_DIR
set -euo pipefail
dir=$1/properties
echo "== Regimes hit by the quick profile (double; RC_PARAMS='${RC_PARAMS:-}') =="
for spec in "rot_properties_rotation:Conversions/double.*" "rot_properties_slerp:Slerp/double.*"; do
  exe=$dir/${spec%%:*}
  [ -x "$exe" ] || { echo "(no $exe)"; continue; }
  "$exe" --gtest_filter="${spec#*:}" 2>&1 | awk '/^\[ RUN/ {print "  " $4} /^ *[0-9.]+% - / {print "      " $0}'
done
