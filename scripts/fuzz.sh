#!/usr/bin/env bash
# Runs every libFuzzer binary of a FOOTLAB_FUZZ build for a while, each on its own working corpus
# seeded from tests/fuzz/corpus/<format>/; crashes, hangs (> 10 s) and leaks land in
# BUILD/fuzz-crashes/<format>/. Prints one line per target (runs, seconds, corpus size, findings)
# and writes them to BUILD/fuzz-summary.txt. Usage: scripts/fuzz.sh BUILD SECONDS_PER_TARGET
# [FORMAT...]: every target, or only the given ones (their lines then added to the summary).
set -uo pipefail
build=$1
seconds=${2:-60}
shift 2 2>/dev/null || shift $#
source_dir=$(cd "$(dirname "$0")/.." && pwd)
summary="$build/fuzz-summary.txt"
# The targets write their input (and some readers their outputs) to a scratch folder on every
# execution: on tmpfs when there is one, so that fsync costs nothing; removed at the end.
scratch=$(mktemp -d "$( [ -w /dev/shm ] && echo /dev/shm || echo "${TMPDIR:-/tmp}")/footlab-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export TMPDIR=$scratch
if [ $# -eq 0 ]; then
  : >"$summary"
  binaries=("$build"/fuzz/fuzz_*)
else
  binaries=()
  for format in "$@"; do binaries+=("$build/fuzz/fuzz_$format"); done
fi
found=0
for binary in "${binaries[@]}"; do
  [ -x "$binary" ] || continue
  format=${binary##*/fuzz_}
  corpus="$build/fuzz-corpus/$format"
  crashes="$build/fuzz-crashes/$format"
  mkdir -p "$corpus" "$crashes"
  cp -n "$source_dir/tests/fuzz/corpus/$format"/* "$corpus"/ 2>/dev/null
  log="$build/fuzz-$format.log"
  start=$SECONDS
  "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" >"$log" 2>&1
  status=$?
  elapsed=$((SECONDS - start))  # shorter than asked when a finding stopped the target
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  findings=$(find "$crashes" -type f | wc -l)
  line="$format: ${runs:-?} runs in ${elapsed} s, corpus $(find "$corpus" -type f | wc -l) inputs, $findings findings (exit $status)"
  echo "$line" | tee -a "$summary"
  [ "$findings" -eq 0 ] && [ "$status" -eq 0 ] || found=1
done
[ -s "$summary" ] || { echo "fuzz: no fuzz_* binary in $build/fuzz" >&2; exit 1; }
exit $found
