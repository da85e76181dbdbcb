#!/bin/sh
# A command's standard output that cannot be written (/dev/full: every write is ENOSPC) is an
# error naming it, with exit code 2; the exit code was 0 and nothing said the output was lost.
#   full_stdout_test.sh PEDGAIT_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e /dev/full ] || { echo "no /dev/full here"; exit 77; }
"$bin" run --gait trot --scenario "$src/scenarios/paper-fig12.yaml" --out "$tmp/run" \
  --no-figures >/dev/null || { echo "the run failed"; exit 1; }
checks="compare $tmp/run $tmp/run|compare --json $tmp/run $tmp/run"
# urdf needs the physics model in the build
if "$bin" urdf >/dev/null 2>&1; then checks="urdf|$checks"; fi
IFS='|'
for args in $checks; do
  IFS=' '
  # shellcheck disable=SC2086 # the arguments are split on purpose
  err=$("$bin" $args 2>&1 >/dev/full)
  rc=$?
  [ "$rc" -eq 2 ] || { echo "$args > /dev/full: exit $rc, expected 2 ($err)"; exit 1; }
  case "$err" in
    "pedgait: standard output: cannot be written"*) ;;
    *) echo "$args > /dev/full: '$err'"; exit 1 ;;
  esac
  # shellcheck disable=SC2086
  "$bin" $args >/dev/null || { echo "$args > /dev/null: exit $?"; exit 1; }
  IFS='|'
done
echo "ok"
