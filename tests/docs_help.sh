#!/usr/bin/env bash
# docs/commands.md quotes `btforge --help` and `btforge COMMAND --help` in fenced blocks: the
# block after "## Commands" is the top-level help, the block after "### btforge COMMAND" that
# command's. This check fails when a quoted block is not what the binary prints, so the page
# cannot drift from the flags; `--update` rewrites the blocks from the binary.
# Usage: tests/docs_help.sh BTFORGE [--update]
set -euo pipefail
btforge=${1:?usage: docs_help.sh BTFORGE [--update]}
mode=${2:-check}
here=$(cd "$(dirname "$0")/.." && pwd)
page="$here/docs/commands.md"
# Called by its name, so the quoted Usage lines read "btforge", not the build path.
PATH="$(cd "$(dirname "$btforge")" && pwd):$PATH"
btforge=$(basename "$btforge")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Which help a heading's next fenced block quotes: "" for the top level, else the command.
awk -v tmp="$tmp" -v bin="$btforge" '
  function helpfile(cmd,   f, c) {
    f = tmp "/help." (cmd == "" ? "top" : cmd)
    c = bin (cmd == "" ? "" : " " cmd) " --help > \"" f "\" 2>&1"
    system(c)
    return f
  }
  /^## Commands$/          { want = "top"; print; next }
  /^### btforge [a-z]+$/   { want = $3; print; next }
  /^```$/ && want != "" && !inblock {
    print
    f = helpfile(want == "top" ? "" : want)
    while ((getline line < f) > 0) lines[++n] = line
    while (n > 0 && lines[n] == "") n--
    for (i = 1; i <= n; i++) print lines[i]
    n = 0; close(f)
    inblock = 1; skipping = 1; want = ""
    next
  }
  inblock && /^```$/ { inblock = 0; skipping = 0; print; next }
  skipping { next }
  { print }
' "$page" > "$tmp/page.md"

if [ "$mode" = "--update" ]; then
  cp "$tmp/page.md" "$page"
  echo "docs_help: docs/commands.md rewritten from $btforge"
  exit 0
fi
if ! diff -u "$page" "$tmp/page.md"; then
  echo "docs_help: docs/commands.md does not quote the binary's --help (run tests/docs_help.sh BTFORGE --update)" >&2
  exit 1
fi
echo "docs_help: every --help block in docs/commands.md is what $btforge prints"
