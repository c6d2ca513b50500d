# Sourced by the checkpoint tests.
# wait_for FILE SECONDS [LOG]: returns once FILE exists (checkpoints appear
# by rename, so complete), polling every 0.02 s; after SECONDS says so,
# prints LOG and exits the test with 1.
wait_for() {
  _polls=$(($2 * 50)) _i=0
  while [ ! -f "$1" ] && [ $_i -lt $_polls ]; do sleep 0.02; _i=$((_i + 1)); done
  [ -f "$1" ] || { echo "no $1 after $2 s"; [ -n "${3:-}" ] && cat "$3"; exit 1; }
}
# kill_at_checkpoint DIR PID SECONDS: once DIR holds a checkpoint-<step>.bin
# (or after SECONDS), kills PID with SIGKILL, waits for it, and sets
# checkpoint_step to the newest step there (empty if none appeared).
kill_at_checkpoint() {
  _polls=$(($3 * 50)) _i=0
  while ! ls "$1"/checkpoint-*.bin > /dev/null 2>&1 && [ $_i -lt $_polls ]; do
    sleep 0.02; _i=$((_i + 1))
  done
  kill -KILL "$2" 2> /dev/null
  wait "$2" 2> /dev/null
  checkpoint_step=$(ls "$1"/checkpoint-*.bin 2> /dev/null |
    sed 's/.*checkpoint-\([0-9]*\).bin/\1/' | sort -n | tail -1)
}
