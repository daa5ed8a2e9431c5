#!/usr/bin/env bash
# The installed tools find their data in PREFIX/share/skinwbc, not in the source tree: the
# defaults they print point there, the scenario list comes from there, and a scenario's controller
# config resolves its URDF there.
set -euo pipefail
prefix=$1
unset SKINWBC_DATA_DIR
share="$prefix/share/skinwbc"
fail() { echo "FAIL: $*"; exit 1; }

help=$("$prefix/bin/skinwbc-scenario" --help)
grep -qF "$share/host/sim/scenarios" <<< "$help" || fail "skinwbc-scenario's --scenarios default is not $share/host/sim/scenarios"
grep -qF "$share/host/model/robots" <<< "$help" || fail "skinwbc-scenario's --robots default is not $share/host/model/robots"
help=$("$prefix/bin/skinwbc-table-5-3" --help)
grep -qF "$share/host/model/robots/humanoid23.urdf" <<< "$help" || fail "skinwbc-table-5-3's --urdf default is not in $share"

want=$(ls "$share/host/sim/scenarios"/*.yaml | wc -l)
[ "$want" -ge 8 ] || fail "only $want scenario files installed"
got=$("$prefix/bin/skinwbc-scenario" --list | wc -l)
[ "$got" -eq "$want" ] || fail "--list shows $got scenarios, $want are installed"
echo "skinwbc-scenario --list: $got scenarios from $share"

for c in "$share"/host/sim/scenarios/controllers/*.yaml; do
  "$prefix/bin/skinwbc-controller" "$c" --check > /dev/null || fail "$c: --check failed in the install"
done
echo "every installed scenario controller config passes --check"
