#!/usr/bin/env bash
# docs/architecture.md's checklist "A scenario", walked with a new file in a scratch directory:
# 1. the file (here balance's runs under a new name) is found and listed;
# 3. without baselines its bounds are refused; with them they hold; a bound looser than 3x its
#    baseline is refused again;
# 4. it runs in direct mode, and prints the thesis's figures from the file's `thesis`.
set -euo pipefail
scenario=$1 src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$dir/baselines"
sed -e 's/^name: balance$/name: checklist-probe/' -e 's/^thesis: .*/thesis: "the probe'"'"'s figure 1.5 mm"/' "$src/balance.yaml" > "$dir/checklist-probe.yaml"
grep -q '^name: checklist-probe$' "$dir/checklist-probe.yaml" || fail "the copy did not take the new name"

# 1. Listed.
"$scenario" --scenarios "$dir" --list > "$dir/list.txt"
cat "$dir/list.txt"
[ "$(wc -l < "$dir/list.txt")" -eq 1 ] || fail "--list shows $(wc -l < "$dir/list.txt") scenarios, expected 1"
grep -q '^checklist-probe ' "$dir/list.txt" || fail "--list does not show checklist-probe"

# 3. Bounds against baselines.
if "$scenario" --check-bounds "$dir/checklist-probe.yaml" > "$dir/bounds.txt"; then fail "bounds without baselines were accepted"; fi
cat "$dir/bounds.txt"
grep -q ' 2 looser than their baselines allow or without one' "$dir/bounds.txt" || fail "expected both bounds refused without baselines"
sed 's/\.\.\/balance\.yaml/..\/checklist-probe.yaml/g' "$src/baselines/balance.yaml" > "$dir/baselines/checklist-probe.yaml"
"$scenario" --check-bounds "$dir/checklist-probe.yaml" | tee "$dir/bounds.txt"
grep -q ' 0 looser than their baselines allow or without one' "$dir/bounds.txt" || fail "the bounds do not hold their baselines"
base=$(sed -n 's/^  side_swing.com_rmse_mm: //p' "$dir/baselines/checklist-probe.yaml")
[ -n "$base" ] || fail "no side_swing baseline read"
loose=$(awk -v b="$base" 'BEGIN { printf "%.6f", 3.5 * b }')
sed -i "s/{key: side_swing.com_rmse_mm, thesis: 0.03, max: [0-9.]*}/{key: side_swing.com_rmse_mm, thesis: 0.03, max: $loose}/" "$dir/checklist-probe.yaml"
grep -q "max: $loose" "$dir/checklist-probe.yaml" || fail "the bound was not loosened"
if "$scenario" --check-bounds "$dir/checklist-probe.yaml" > "$dir/bounds.txt"; then fail "a bound 3.5x its baseline ($loose mm) was accepted"; fi
grep -q ' 1 looser than their baselines allow or without one' "$dir/bounds.txt" || fail "expected the one loosened bound refused"

# 4. Direct mode, one short run.
"$scenario" "$dir/checklist-probe.yaml" --only side_swing --duration 0.5 | tee "$dir/run.txt"
grep -q '^side_swing ' "$dir/run.txt" || fail "no side_swing row in the table"
grep -qF "thesis: the probe's figure 1.5 mm" "$dir/run.txt" || fail "the thesis line is not the file's"
echo "checklist 'A scenario': listed, bounds held and refused as they should, ran"
