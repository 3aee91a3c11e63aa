#!/usr/bin/env bash
# Puts KaTeX's stylesheet and fonts into book/src/katex/, so that the built book typesets its
# mathematics without loading anything from another host. The files are committed; this script
# says where they come from and makes them again. The version must be the one mdbook-katex
# renders with (mdbook-katex 0.10.0 uses KaTeX 0.16.4).
set -euo pipefail
version=0.16.4
sha256=079333bb5ea5501b3636e40301f7af8b68663d7cd51d1b20eae02442b73c6973
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "katex@$version" > /dev/null)
echo "$sha256  $work/katex-$version.tgz" | sha256sum --check --quiet
tar -xzf "$work/katex-$version.tgz" -C "$work"
out="$here/src/katex"
rm -rf "$out" && mkdir -p "$out/fonts"
cp "$work/package/dist/fonts/"*.woff2 "$out/fonts/"
cp "$work/package/LICENSE" "$out/LICENSE"
# Every browser that reads woff2 is served it; drop the woff and ttf fallbacks, not shipped.
sed -E 's/,url\(fonts\/[A-Za-z0-9_-]+\.(woff|ttf)\) format\("(woff|truetype)"\)//g' \
  "$work/package/dist/katex.min.css" > "$out/katex.min.css"
if grep -qE '\.(woff|ttf)\)' "$out/katex.min.css"; then
  echo "fetch-katex: fallback fonts still referenced" >&2
  exit 1
fi
echo "KaTeX $version: $(ls "$out/fonts" | wc -l) fonts and katex.min.css in $out"
