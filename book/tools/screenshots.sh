#!/usr/bin/env bash
# Screenshots of the built book in headless Chromium, for a person to look at its layout: every
# page of the book (or the pages named after the folder, e.g. chapter2-spheres) at 1280 and at
# 400 pixels wide, into a folder (default target/book-screenshots).
#   book/tools/screenshots.sh [FOLDER [PAGE...]]
# Build the book first (mdbook build book). Needs Debian's chromium (apt-get install chromium).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$here/target/book-screenshots}
shift || true
mkdir -p "$out"
pages=("$@")
if [ ${#pages[@]} -eq 0 ]; then
  # Every page the book's contents list, in its order.
  mapfile -t pages < <(grep -o '([a-z0-9-]*\.md)' "$here/book/src/SUMMARY.md" | tr -d '()' | sed 's/\.md$//')
fi
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "screenshots: no chromium on PATH (apt-get install chromium)" >&2
  exit 1
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
for page in "${pages[@]}"; do
  if [ ! -f "$here/book/book/$page.html" ]; then
    echo "screenshots: no built page $page (run mdbook build book)" >&2
    exit 1
  fi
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
