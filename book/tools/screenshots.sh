#!/usr/bin/env bash
# Screenshots of the built book in headless Chromium, to look at its layout: three chapters at
# 1280 and at 400 pixels wide, full page, into a folder (default target/book-screenshots).
# Build the book first (mdbook build book). Needs Debian's chromium (apt-get install chromium).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/target/book-screenshots}
mkdir -p "$out"
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "screenshots: no chromium on PATH (apt-get install chromium)" >&2
  exit 1
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
for page in chapter1-light chapter6-refraction chapter8-indirect; do
  for width in 1280 400; do
    # A tall window: the whole page, or most of it, in one picture.
    "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
      --disable-background-networking --disable-component-update --disable-sync \
      --user-data-dir="$profile" --hide-scrollbars --window-size="$width,6000" \
      --screenshot="$out/$page-$width.png" "file://$here/book/book/$page.html" \
      > /dev/null 2>&1
    echo "$out/$page-$width.png"
  done
done
