#!/usr/bin/env bash
# Shows, on fresh copies of the course, that `cargo learn` loses none of a learner's work and
# that Ctrl-C ends a stuck check at once. Each step prints what it did and what is left;
# the script stops with an error at the first step that does not do what it says.
#   learn/tools/keeps-your-work.sh [FOLDER]     (default: a new temporary folder)
# `learn/tests/keep.rs` asserts the same; this is the version a person can watch.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
cargo build --quiet --manifest-path "$here/Cargo.toml" -p learn
learn="${CARGO_TARGET_DIR:-$here/target}/debug/learn"
fail() { echo "FAILED: $*" >&2; exit 1; }
say() { printf '\n== %s\n' "$*"; }

say "1. A half-written function, then the book's solution applied over it"
"$learn" new 4 "$work/four" > /dev/null
shading="$work/four/stages/stage4_shadows/src/shading.rs"
sed -i 's/let _ = (scene, hit, epsilon);/let mine = hit.point + epsilon * hit.normal; let _ = (scene, mine);/' "$shading"
grep -q "let mine" "$shading" || fail "the edit did not take"
"$learn" solution light_visible --apply --copy "$work/four" | tail -2
grep -q "let mine" "$work/four/replaced/light_visible.1.rs" || fail "the half-written body was not kept"
echo "kept: $(grep -o 'let mine[^;]*;' "$work/four/replaced/light_visible.1.rs")  (replaced/light_visible.1.rs)"

say "2. The same solution applied again: nothing of the learner's to keep, nothing changed"
before=$(sha256sum "$shading")
"$learn" solution light_visible --apply --copy "$work/four" | tail -1
[ "$before" = "$(sha256sum "$shading")" ] || fail "the file changed"
[ ! -e "$work/four/replaced/light_visible.2.rs" ] || fail "a second copy was written for nothing"

say "3. A second version of the learner's, applied over again: a second file, the first untouched"
sed -i 's/epsilon: f64) -> bool {/epsilon: f64) -> bool {\n    \/\/ try two/' "$shading"
"$learn" solution light_visible --apply --copy "$work/four" | tail -1
grep -q "try two" "$work/four/replaced/light_visible.2.rs" || fail "the second version was not kept"
grep -q "let mine" "$work/four/replaced/light_visible.1.rs" || fail "the first version was overwritten"
ls "$work/four/replaced"

say "4. next from a chapter whose check has not passed, then next --anyway with a later function edited"
"$learn" new 1 "$work/one" > /dev/null
if "$learn" next "$work/one" > "$work/next.txt" 2>&1; then fail "next moved on without a passed check"; fi
tail -1 "$work/next.txt"
scene="$work/one/common/src/scene.rs"
sed -i 's|let mut closest: Option<(usize, f64)>|// my own loop, written while at chapter 1\n        let mut closest: Option<(usize, f64)>|' "$scene"
"$learn" next "$work/one" --anyway | grep "Kept your own" || fail "next did not say it kept the function"
grep -q "my own loop" "$scene" || fail "next emptied the learner's Scene::closest_hit"
echo "still in common/src/scene.rs: $(grep -o '// my own loop.*' "$scene")"

say "5. Ctrl-C during a check whose stage never ends"
"$learn" new 1 "$work/stuck" > /dev/null
for name in CameraRays::through CameraRays::through_pixel Sphere::intersect Sphere::normal \
  Hit::on_sphere flat irradiance stage1_light::radiance; do
  "$learn" solution "$name" --apply --copy "$work/stuck" > /dev/null
done
sed -i 's/let Some(hit) = scene.hit(ray) else {/while ray.origin.x.is_finite() { std::hint::spin_loop(); }\n    let Some(hit) = scene.hit(ray) else {/' \
  "$work/stuck/stages/stage1_light/src/shading.rs"
setsid "$learn" check "$work/stuck" --size 16 > "$work/stuck.txt" 2>&1 &
check=$!
stage="$(cd "$work/stuck" && pwd)/target/debug/stage1_light"
until pgrep -f "^$stage" > /dev/null; do
  kill -0 "$check" 2> /dev/null || fail "the check ended before the stage ran: $(tail -3 "$work/stuck.txt")"
  sleep 0.05
done
sleep 0.3
start=$(date +%s.%N)
kill -INT -- "-$check"   # the whole process group, as a terminal's Ctrl-C does
code=0
wait "$check" || code=$?
end=$(date +%s.%N)
echo "learn exited with code $code, $(echo "($end - $start) * 1000" | bc | cut -d. -f1) ms after Ctrl-C"
[ "$code" = 130 ] || fail "exit code $code, not 130"
if pgrep -f "^$stage" > /dev/null; then fail "the stage is still running"; fi
echo "no stage1_light left running"

say "All kept. The copies are in $work"
