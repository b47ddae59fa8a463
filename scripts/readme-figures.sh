#!/usr/bin/env bash
# Puts the generated headline tables into README.md: every block between
#   <!-- BEGIN docs/figures/NAME.md -->  and  <!-- END docs/figures/NAME.md -->
# is replaced by that file's contents (scripts/figures.sh writes them). Nothing in those blocks is
# written by hand; run scripts/figures.sh (or this script after it) to refresh them.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - <<'PY'
import re, pathlib, sys
readme = pathlib.Path("README.md")
text = readme.read_text()
def fill(m):
    name = m.group(1)
    body = pathlib.Path(name).read_text().rstrip("\n")
    return f"<!-- BEGIN {name} -->\n{body}\n<!-- END {name} -->"
new, n = re.subn(r"<!-- BEGIN (docs/figures/[\w.-]+\.md) -->.*?<!-- END \1 -->", fill, text, flags=re.S)
readme.write_text(new)
print(f"readme-figures: {n} blocks filled", file=sys.stderr)
PY
