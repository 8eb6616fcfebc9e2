#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for SECONDS (default 60) each, two at a time, on
# seed corpora written by make_fuzz_seeds (plus the shared ADI recordings when ../shared is
# there). Fails on any finding: a crash, a sanitizer report, a timeout, running out of memory, or
# an exception other than tofmpi::Error. The input that triggered it is kept under
# BUILD/fuzz-findings/ and the target's log is printed.
#   tests/fuzz/run_fuzzers.sh BUILD [SECONDS]
set -euo pipefail
build=$(cd "$1" && pwd)
secs=${2:-60}
repo=$(cd "$(dirname "$0")/../.." && pwd)
corpus=$build/fuzz-corpus
findings=$build/fuzz-findings
rm -rf "$corpus" "$findings"
mkdir -p "$findings"
shared=()
[ -d "$repo/../shared/data/adi" ] && shared=("$repo/../shared")
"$build/tests/fuzz/make_fuzz_seeds" "$corpus" "${shared[@]}"
export TMPDIR=${TMPDIR:-/tmp}

run_one() {
  local target=$1 name
  name=$(basename "$target")
  name=${name#fuzz_}
  mkdir -p "$corpus/$name"
  if ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     "$target" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="$findings/$name-" "$corpus/$name" \
       >"$build/fuzz-$name.log" 2>&1; then
    echo "fuzz_$name: no finding in ${secs} s ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz-$name.log" | grep -o '[0-9]*$') runs)"
  else
    echo "fuzz_$name: FINDING (input kept in $findings/); the log's end:"
    tail -60 "$build/fuzz-$name.log"
    return 1
  fi
}
export -f run_one
export build secs corpus findings

status=0
ls "$build"/tests/fuzz/fuzz_* | xargs -P 2 -I{} bash -c 'run_one {}' || status=1
exit $status
