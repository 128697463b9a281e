#!/usr/bin/env bash
# Runs every `build/footlab ...` command of README.md, in a scratch folder laid out like the
# repository (build/ is the build folder itself, examples/ a copy), and fails on the first that
# does not exit with 0. Usage: readme_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
if [ ! -x "$build_dir/footlab" ]; then
  echo "the README runs build/footlab, but $build_dir/footlab is not an executable" >&2
  exit 1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/experiments" "$scratch/planners"
ln -s "$(cd "$build_dir" && pwd)" "$scratch/build"
cp -r "$source_dir/examples" "$scratch/examples"
cp -r "$source_dir/experiments/configs" "$scratch/experiments/configs"
cp -r "$source_dir/planners/robot" "$scratch/planners/robot"
cd "$scratch"
count=0
while IFS= read -r line; do
  command=${line%%#*}  # drop trailing comments
  echo "+ $command"
  if ! bash -c "$command" >/dev/null 2>"$scratch/stderr"; then
    echo "README example failed: $command" >&2
    cat "$scratch/stderr" >&2
    exit 1
  fi
  count=$((count + 1))
done < <(grep -E '^build/footlab ' "$source_dir/README.md")
echo "$count README examples ran"
[ "$count" -gt 0 ]
