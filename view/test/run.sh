#!/usr/bin/env bash
# The browser test of `tumble view` (view/test/view.test.mjs) on three pages: an ellipsoid (LAM),
# the OBJ shape with Hapke, and a case of `tumble reproduce`. Needs Debian's Chromium
# (/usr/bin/chromium) and the npm packages of view/package-lock.json; installs what is missing.
# Usage: view/test/run.sh [TUMBLE_BINARY] [SCREENSHOT_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/target/release/tumble}
shots=${2:-}
if [[ ! -x /usr/bin/chromium ]]; then
  echo "installing Debian's chromium"
  if ! apt-get install -y -q chromium >/dev/null 2>&1; then
    apt-get update -q >/dev/null && apt-get install -y -q chromium >/dev/null
  fi
fi
cd "$root/view"
[[ -d node_modules/playwright-core ]] || npm ci --no-audit --no-fund --loglevel=error
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$root/examples" && "$bin" view lam_ellipsoid_fixed.toml --out "$work/lam" 2>/dev/null)
(cd "$root/examples" && "$bin" view obj_mesh_hapke.toml --out "$work/obj" 2>/dev/null)
"$bin" reproduce --days 20 --out "$work/reproduce" >/dev/null 2>&1
for page in lam obj; do
  echo "--- view of examples/$page"
  node test/view.test.mjs "$work/$page/view.html" "$work/$page/attitudes.csv" ${shots:+"$shots/$page"}
done
for case_dir in "$work"/reproduce/cases/*/; do
  name=$(basename "$case_dir")
  echo "--- reproduce case $name"
  node test/view.test.mjs "$case_dir/view.html" "$case_dir/attitudes.csv" ${shots:+"$shots/$name"}
done
