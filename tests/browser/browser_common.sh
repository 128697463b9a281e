# Sourced by the browser tests: SOURCE_DIR BUILD_DIR [KEEP_DIR] into source_dir, build_dir, keep;
# Chromium into `browser` (or exit 1); a scratch folder `scratch`, removed on exit.
source_dir=$1
build_dir=$2
keep=${3:-}
browser=$(command -v chromium || true)
if [ -z "$browser" ]; then
  echo "chromium is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
