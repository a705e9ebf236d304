#!/usr/bin/env bash
# Runs every command line of commands.txt with BIN as `sagittal`, each in a fresh directory
# holding the fixtures, and records what it printed and wrote under OUT (one folder a line):
# stdout, stderr, the exit code and every file it left, wall times masked. Two trees'
# outputs are then compared with `diff -r`, the check that a refactor changed no behaviour:
#
#   tests/same_output/run.sh OLD_BIN /tmp/before
#   tests/same_output/run.sh NEW_BIN /tmp/after
#   diff -r /tmp/before /tmp/after && echo same
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 BIN OUT" >&2
  exit 2
fi
bin=$(realpath "$1")
out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rm -rf "$out"
mkdir -p "$out"
shim=$(mktemp -d)
trap 'rm -rf "$shim"' EXIT
# A copy named `sagittal`, so that usage lines (clap takes the name from argv[0]) read alike.
cp "$bin" "$shim/sagittal"

# What differs between two runs of one binary, masked: wall times, and how many postures the
# pruned search evaluated (its threads share bounds, so the count varies; its result does not).
# The rest is kept byte for byte.
mask() {
  sed -E \
    -e 's/[0-9]+(\.[0-9]+)? ?(ms|s) (wall|of wall)/<wall>/g' \
    -e 's/"(wall_seconds|wall_s|elapsed_s|seconds)": *[0-9.e+-]+/"\1": <wall>/g' \
    -e 's/(took|in) [0-9]+(\.[0-9]+)? ?(ms|s)\b/\1 <wall>/g' \
    -e 's/"(elapsed_seconds|evaluated)": *[0-9.e+-]+/"\1": <varies>/g' \
    -e 's/\([0-9]+ evaluated, [0-9.]+ of the grid/(<varies> evaluated, <varies> of the grid/g' \
    -e 's/"wall_time": *[0-9.e+-]+/"wall_time": <wall>/g' \
    -e 's/ steps, [0-9.]+ s;/ steps, <wall>;/g' \
    -e 's/^(report: .*) \([0-9.]+ s\)$/\1 (<wall>)/' \
    -e 's/\["([a-z-]+)",[0-9.e+-]+\]/["\1",<wall>]/g' \
    -e 's/^[0-9a-f]{64} [0-9]+ timing\.json$/<hash and size of timing.json: wall times>/'
}

n=0
while IFS= read -r line; do
  case "$line" in '' | '#'*) continue ;; esac
  n=$((n + 1))
  case_dir="$out/$(printf '%02d' "$n")"
  work=$(mktemp -d)
  cp "$here/m.csv" "$here/m.json" "$work/"
  cp -r "$root/tests/golden" "$work/golden"
  mkdir -p "$case_dir"
  printf '%s\n' "$line" >"$case_dir/command"
  set +e
  (cd "$work" && PATH="$shim:$PATH" bash -c "$line") >"$case_dir/stdout" 2>"$case_dir/stderr"
  echo $? >"$case_dir/code"
  set -e
  # Every file the line left beside the fixtures, timing.json (wall times only) excepted.
  (cd "$work" && find . -type f ! -name timing.json ! -path ./m.csv ! -path ./m.json -print | LC_ALL=C sort) |
    while IFS= read -r f; do
      if [ "${f#./golden/}" != "$f" ] && cmp -s "$work/$f" "$root/tests/$f"; then continue; fi
      mkdir -p "$case_dir/files/$(dirname "$f")"
      case "$f" in
        *.svg | *.png) cp "$work/$f" "$case_dir/files/$f" ;;
        *) mask <"$work/$f" >"$case_dir/files/$f" ;;
      esac
    done
  for f in "$case_dir/stdout" "$case_dir/stderr"; do mask <"$f" >"$f.tmp" && mv "$f.tmp" "$f"; done
  rm -rf "$work"
  echo "$n: exit $(cat "$case_dir/code"): $line" >&2
done <"$here/commands.txt"
echo "$n command lines recorded in $out" >&2
