# Sourced by the checkpoint tests.
# wait_for FILE SECONDS [LOG]: returns once FILE exists (checkpoints appear
# by rename, so complete), polling every 0.02 s; after SECONDS says so,
# prints LOG and exits the test with 1.
wait_for() {
  _polls=$(($2 * 50)) _i=0
  while [ ! -f "$1" ] && [ $_i -lt $_polls ]; do sleep 0.02; _i=$((_i + 1)); done
  [ -f "$1" ] || { echo "no $1 after $2 s"; [ -n "${3:-}" ] && cat "$3"; exit 1; }
}
