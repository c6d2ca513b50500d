#!/bin/sh
# The parameter reference in doc/ is the code's: doc/parameters.prm equals
# `kessel --print-parameters` and doc/parameters.md equals `kessel
# --print-parameters markdown`, and every real-valued entry names its unit.
# After changing a parameter, regenerate both files:
#   build/kessel --print-parameters > doc/parameters.prm
#   build/kessel --print-parameters markdown > doc/parameters.md
# usage: parameter_reference.sh KESSEL
set -u
kessel=$1
doc=$(cd "$(dirname "$0")/../../doc" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
check() { # FORMAT FILE
  "$kessel" --print-parameters "$1" > "$out/$1" 2>&1 ||
    { echo "FAIL: kessel --print-parameters $1"; failures=$((failures + 1)); return; }
  if diff -u "$doc/$2" "$out/$1" > "$out/$1.diff"; then
    echo "ok: doc/$2 is the code's ($(grep "$3" "$doc/$2" | grep -vc '^| Parameter |') entries)"
  else
    echo "FAIL: doc/$2 and the code disagree:"; head -40 "$out/$1.diff"
    failures=$((failures + 1))
  fi
}
check prm parameters.prm '^ *set '
check markdown parameters.md '^| '
if "$kessel" --print-parameters units > "$out/units"; then
  echo "ok: every real-valued entry names its unit"
else
  echo "FAIL: real-valued entries without a unit:"; cat "$out/units"
  failures=$((failures + 1))
fi
exit $failures
