#!/usr/bin/env bash
# Bundles the page's code and three.js into crates/tumble/assets/viewer.js, the one script the
# view's HTML carries (crates/tumble/src/view.rs includes it). Run after editing view/src/; the
# versions are pinned in package-lock.json, so the same inputs give the same bytes, and
# `view/build.sh --check` (run by .ci/run) fails when the committed bundle is not what the
# sources give.
set -euo pipefail
cd "$(dirname "$0")"
[[ -d node_modules ]] || npm ci --no-audit --no-fund --loglevel=error
out=../crates/tumble/assets/viewer.js
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
./node_modules/.bin/esbuild src/main.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=inline --log-level=warning --outfile="$tmp"
if [[ ${1:-} == --check ]]; then
  cmp -s "$tmp" "$out" || { echo "view/build.sh: $out is not what view/src gives; run view/build.sh" >&2; exit 1; }
  echo "view bundle up to date ($(wc -c < "$out") bytes)"
else
  cp "$tmp" "$out"
  echo "wrote $out ($(wc -c < "$out") bytes)"
fi
