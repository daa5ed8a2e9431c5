#!/usr/bin/env bash
# No robot's names in library code (issue [icub] 7): the names of humanoid23 and iCub and of their
# links and joints (r_forearm, l_sole, pelvis, r_shoulder_pitch, ...; the URDFs are the oracle)
# appear in no statement of common/, firmware/ or host's libraries (host/*/src, host/*/include);
# comments may cite them. Configs, scenario files, apps and tests may name them.
# Also: the check finds a name planted in a copy of a library file (it can fail).
set -euo pipefail
root=$1
names=$(mktemp) code=$(mktemp)
trap 'rm -f "$names" "$code"' EXIT
for urdf in "$root/host/model/robots/humanoid23.urdf" "$root/host/model/robots/icub/iCubGazeboV2_7.urdf"; do
  [ -s "$urdf" ] || { echo "FAIL: no $urdf"; exit 1; }
  # Every robot, link and joint name but the plain words of 5 letters or fewer ("head", "chest").
  grep -oE '<(link|joint) name="[^"]+"' "$urdf" | sed 's/.*name="//; s/"$//' | grep -E '_|.{6}' || [ $? -eq 1 ]
  grep -oE '<robot name="[^"]+"' "$urdf" | sed 's/.*name="//; s/"$//'
done | sort -u > "$names"
n=$(wc -l < "$names")
[ "$n" -ge 100 ] || { echo "FAIL: only $n names read from the URDFs"; exit 1; }
# Each library source without its comments (// to the end of the line), as FILE:LINE:CODE.
strip() { sed -E 's://.*$::' "$1" | awk -v f="$1" '{ print f ":" NR ":" $0 }'; }
scan() {
  : > "$code"
  while IFS= read -r f; do strip "$f" >> "$code"; done
  grep -wFf "$names" "$code" || [ $? -eq 1 ]  # 1: no name found
}
hits=$(find "$root/common" "$root/firmware" "$root"/host/*/src "$root"/host/*/include -name '*.[ch]pp' | sort | scan)
if [ -n "$hits" ]; then
  echo "FAIL: library code names a robot's links or joints (put them in the robot's stance file, a config or a scenario file):"
  echo "$hits"
  exit 1
fi
planted=$(mktemp)
printf 'int f() { return frame_id("r_forearm"); }  // planted\n' > "$planted"
probe=$(echo "$planted" | scan)
rm -f "$planted"
[ -n "$probe" ] || { echo "FAIL: the check did not find a name planted in code"; exit 1; }
echo "no robot names: $n robot, link and joint names, none in library code"
