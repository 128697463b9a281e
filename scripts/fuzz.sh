#!/usr/bin/env bash
# Runs every libFuzzer binary of a FOOTLAB_FUZZ build for a while, each on its own working corpus
# seeded from tests/fuzz/corpus/<format>/; crashes, hangs (> 10 s) and leaks land in
# BUILD/fuzz-crashes/<format>/. Prints one line per target (runs, seconds, corpus size, findings)
# and writes them to BUILD/fuzz-summary.txt. Usage: scripts/fuzz.sh BUILD SECONDS_PER_TARGET
set -uo pipefail
build=$1
seconds=${2:-60}
source_dir=$(cd "$(dirname "$0")/.." && pwd)
summary="$build/fuzz-summary.txt"
: >"$summary"
found=0
for binary in "$build"/fuzz/fuzz_*; do
  [ -x "$binary" ] || continue
  format=${binary##*/fuzz_}
  corpus="$build/fuzz-corpus/$format"
  crashes="$build/fuzz-crashes/$format"
  mkdir -p "$corpus" "$crashes"
  cp -n "$source_dir/tests/fuzz/corpus/$format"/* "$corpus"/ 2>/dev/null
  log="$build/fuzz-$format.log"
  "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" >"$log" 2>&1
  status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  findings=$(find "$crashes" -type f | wc -l)
  line="$format: ${runs:-?} runs in ${seconds} s, corpus $(find "$corpus" -type f | wc -l) inputs, $findings findings (exit $status)"
  echo "$line" | tee -a "$summary"
  [ "$findings" -eq 0 ] && [ "$status" -eq 0 ] || found=1
done
[ -s "$summary" ] || { echo "fuzz: no fuzz_* binary in $build/fuzz" >&2; exit 1; }
exit $found
