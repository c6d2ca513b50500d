#!/bin/sh
# `kessel --help` lists every command, `kessel COMMAND --help` prints that
# command's usage and options and exits 0 (even with other arguments), and
# an unknown option names the command's usage and points to --help.
# usage: help.sh KESSEL
set -u
kessel=$1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
out=$(mktemp)
trap 'rm -f "$out"' EXIT

"$kessel" --help > "$out" 2>&1 || fail "kessel --help exits $?"
for command in run periodicity mesh centerline network map pipeline convert; do
  grep -q "^  kessel $command " "$out" || fail "kessel --help does not list '$command'"
  if "$kessel" $command --help > "$out.c" 2>&1; then
    head -1 "$out.c" | grep -q "^kessel $command: " ||
      fail "kessel $command --help: first line '$(head -1 "$out.c")'"
    grep -q "^Usage:" "$out.c" || fail "kessel $command --help prints no usage"
  else
    fail "kessel $command --help exits non-zero"
  fi
done
"$kessel" mesh --output x --help > "$out.c" 2>&1 && grep -q "^Options:" "$out.c" ||
  fail "kessel mesh --output x --help does not print the options"
for option in --length-unit --format --face-names; do
  grep -q -- "$option" "$out.c" || fail "kessel mesh --help does not describe $option"
done
if "$kessel" mesh cylinder --frobnicate 1 --output x > "$out.c" 2>&1; then
  fail "an unknown option was accepted"
elif ! grep -q "unknown option '--frobnicate'" "$out.c" || ! grep -q -- "--help" "$out.c"; then
  fail "the unknown-option message: $(cat "$out.c")"
fi
"$kessel" frobnicate > "$out.c" 2>&1
[ $? -eq 2 ] && grep -q "unknown command 'frobnicate'" "$out.c" ||
  fail "an unknown command does not exit 2 with its name"
rm -f "$out.c"
[ "$failures" -eq 0 ] && echo "ok: --help for every command"
exit $failures
