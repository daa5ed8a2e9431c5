# Shared by the make results scripts: the shell tests' library, and stamping a results file with
# where it came from. Every run writes into a directory of its own, empty before it.
source "$(dirname "${BASH_SOURCE[0]}")/../hil/lib.sh"
# stamp FILE...: each JSON object in place, with its provenance (the commit, the date, the command).
stamp() {
  local f
  for f in "$@"; do
    [ -s "$f" ] || { echo "FAIL $f: no results" >&2; exit 1; }
    provenance "$f" "$f.stamped"
    mv "$f.stamped" "$f"
  done
}
# fresh: a new empty directory for one run.
fresh() { mktemp -d "${TMPDIR:-/tmp}/skinwbc-results.XXXXXX"; }
