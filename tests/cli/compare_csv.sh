#!/bin/sh
# compare_csv.sh REFERENCE RESULT TOLERANCE [FLOOR]: the two CSV files have
# the same header and rows, and every number agrees within TOLERANCE
# relative to the reference value (or, for values near zero, to FLOOR,
# default 1e-6, of the largest value of its column). Prints the first
# difference and exits 1 otherwise.
awk -F, -v tol="$3" -v floor="${4:-1e-6}" '
  NR == FNR { line[FNR] = $0; n = FNR
              if (FNR > 1) for (j = 1; j <= NF; ++j) {
                s = $j < 0 ? -$j : $j; if (s > big[j]) big[j] = s }
              next }
  { if (FNR > n) { print "extra row " FNR; bad = 1; exit }
    if (FNR == 1) { if ($0 != line[1]) { print "the headers differ"; bad = 1; exit }; next }
    split(line[FNR], a, ",")
    for (j = 1; j <= NF; ++j) {
      if (a[j] == $j) continue
      if (a[j] !~ /^[-+0-9.eE]+$/) { print "row " FNR " column " j ": " $j " vs " a[j]; bad = 1; exit }
      d = $j - a[j]; if (d < 0) d = -d
      s = a[j] < 0 ? -a[j] : a[j]; if (s < floor * big[j]) s = floor * big[j]
      if (d > tol * (s > 1e-300 ? s : 1)) { print "row " FNR " column " j ": " $j " vs " a[j]; bad = 1; exit } } }
  END { if (!bad && FNR != n) { print FNR " rows, the reference " n; bad = 1 }; exit bad }' \
  "$1" "$2"
