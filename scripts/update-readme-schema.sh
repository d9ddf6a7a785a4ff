#!/usr/bin/env bash
# Rewrites README.md's run-file table (between its soarsim schema markers) from
# `soarsim schema --markdown`, after a change to a record's field list.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
/usr/bin/env python3 - "$root/README.md" "$(build/soarsim schema --markdown)" <<'PY'
import sys, pathlib
path, table = pathlib.Path(sys.argv[1]), sys.argv[2] + "\n"
begin, end = "<!-- soarsim schema --markdown: begin -->\n", "<!-- soarsim schema --markdown: end -->"
text = path.read_text()
s, e = text.index(begin) + len(begin), text.index(end)
tmp = path.with_suffix(".md.tmp")
tmp.write_text(text[:s] + table + text[e:])
tmp.replace(path)
PY
git --no-pager diff --stat -- README.md || true
