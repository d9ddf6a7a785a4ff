#!/usr/bin/env bash
# Rewrites the tables generated from soarsim's field and parameter lists, after a
# change to a record's fields or a parameter table: README.md's run-file table
# (soarsim schema --markdown) and scenarios/README.md's key tables (soarsim
# schema --scenario --markdown), each between its marker comments.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
replace() {  # FILE MARKER TABLE
  /usr/bin/env python3 - "$1" "$2" "$3" <<'PY'
import sys, pathlib
path, marker, table = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3] + "\n"
begin, end = "<!-- %s: begin -->\n" % marker, "<!-- %s: end -->" % marker
text = path.read_text()
s, e = text.index(begin) + len(begin), text.index(end)
tmp = path.with_suffix(".md.tmp")
tmp.write_text(text[:s] + table + text[e:])
tmp.replace(path)
PY
}
replace README.md "soarsim schema --markdown" "$(build/soarsim schema --markdown)"
replace scenarios/README.md "soarsim schema --scenario --markdown" "$(build/soarsim schema --scenario --markdown)"
git --no-pager diff --stat -- README.md scenarios/README.md || true
