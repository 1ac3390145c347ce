#!/usr/bin/env bash
# The module map of docs/ARCHITECTURE.md names files by their repository paths: when a file moves
# (session 13 moved the scene's readers from btforge/sim/physics/ to btforge/sim/), a path left
# behind misleads whoever reads the map. This check finds every repository path the document
# cites (btforge/..., cli/..., tests/..., bench/..., cmake/..., fuzz/..., examples/...,
# domains/...) and fails on each that names nothing in the tree. A path may be a folder, a stem
# (`btforge/sim/symbolic_world` for its .hpp and .cpp), a glob (`btforge/sim/start_layout.*`) or
# one brace list (`btforge/planner/failure_closure.{hpp,cpp}`, every member must exist);
# placeholders (`btforge/<module>/`, `btforge/MODULE/FILE.hpp`) are passed over, and the '>'
# closing `<btforge/...>` is not part of the path. --self-test plants wrong paths in a copy of
# the document and expects each to fail.
#   tests/docs_paths.sh ROOT [DOC]             check DOC (default docs/ARCHITECTURE.md) against ROOT
#   tests/docs_paths.sh --self-test ROOT [DOC]
set -uo pipefail

TOKEN='(?<![\w/.-])(btforge|cli|tests|bench|cmake|fuzz|examples|domains)/[\w./*{},<>-]*'

# True when `path` (relative to the current folder) names something: a file or folder, a glob's
# match, or a stem's file.
names_something() {
  local path=$1
  [ -e "$path" ] && return 0
  compgen -G "$path" >/dev/null && return 0
  compgen -G "$path.*" >/dev/null
}

# Every member of a path with at most one brace list, into the array MEMBERS (no subshell: the
# check runs once per cited path).
members() {
  local path=$1
  MEMBERS=()
  if [[ $path =~ ^([^{]*)\{([^}]*)\}(.*)$ ]]; then
    local head=${BASH_REMATCH[1]} tail=${BASH_REMATCH[3]} item
    local -a items
    IFS=, read -r -a items <<<"${BASH_REMATCH[2]}"
    for item in "${items[@]}"; do MEMBERS+=("$head$item$tail"); done
  else
    MEMBERS=("$path")
  fi
}

check() {
  local root=$1 doc=${2:-docs/ARCHITECTURE.md} line token path member count=0 missing=0
  cd "$root" || { echo "docs_paths: cannot enter $root" >&2; return 2; }
  [ -f "$doc" ] || { echo "docs_paths: no document $doc under $root" >&2; return 2; }
  while IFS=: read -r line token; do
    # A placeholder (angle brackets, or a segment in capitals) names no file.
    [[ $token == *"<"* ]] && continue
    [[ $token =~ /[A-Z][A-Z]+(/|\.|$) ]] && continue
    path=$token
    [[ $path =~ ^(.*[^.,:\;\)\>])[.,:\;\)\>]+$ ]] && path=${BASH_REMATCH[1]}
    count=$((count + 1))
    members "$path"
    for member in "${MEMBERS[@]}"; do
      if ! names_something "$member"; then
        echo "$doc:$line: $token   <- no such file or folder ($member)"
        missing=$((missing + 1))
      fi
    done
  done < <(grep -onP "$TOKEN" "$doc")
  if [ $missing -gt 0 ]; then
    echo "docs_paths: $missing of the $count path(s) $doc cites name nothing in the tree"
    return 1
  fi
  echo "docs_paths: the $count path(s) $doc cites all exist"
  return 0
}

self_test() {
  local root=$1 doc=${2:-docs/ARCHITECTURE.md} tmp status=0 planted
  tmp=$(mktemp -d) || return 2
  trap 'rm -rf "$tmp"' RETURN
  cp "$root/$doc" "$tmp/doc.md" || { echo "self-test: cannot copy $root/$doc"; return 2; }
  if ! (check "$root" "$tmp/doc.md" >/dev/null); then
    echo "self-test: the unchanged document fails:"
    (check "$root" "$tmp/doc.md")
    return 1
  fi
  # The moved file at its old place, a file that never was, a brace list with one member
  # missing, a glob that matches nothing, a path at the end of a sentence.
  for planted in 'the reader (`btforge/sim/physics/scene_config.hpp`)' 'see btforge/planner/nowhere.cpp' \
                 'btforge/planner/failure_closure.{hpp,cpp,txt}' 'in `btforge/sim/nowhere.*`' \
                 'as tests/nowhere_rule.sh.'; do
    cp "$tmp/doc.md" "$tmp/planted.md"
    printf '%s\n' "$planted" >>"$tmp/planted.md"
    if (check "$root" "$tmp/planted.md" >/dev/null); then
      echo "self-test: a planted '$planted' was not caught"
      status=1
    fi
  done
  # Placeholders and paths that exist in every form pass.
  cp "$tmp/doc.md" "$tmp/planted.md"
  printf '%s\n' 'btforge/<module>/<file>.hpp btforge/MODULE/FILE.hpp btforge/sim/ btforge/sim/symbolic_world' \
    'btforge/sim/scene_config.* btforge/planner/failure_closure.{hpp,cpp}, tests/docs_paths.sh.' >>"$tmp/planted.md"
  if ! (check "$root" "$tmp/planted.md" >/dev/null); then
    echo "self-test: paths that exist were refused:"
    (check "$root" "$tmp/planted.md")
    status=1
  fi
  [ $status -eq 0 ] && echo "docs_paths self-test: every planted path caught, every real one passed"
  return $status
}

case "${1:-}" in
  --self-test) self_test "${2:?usage: $0 --self-test ROOT [DOC]}" "${3:-docs/ARCHITECTURE.md}" ;;
  *) check "${1:?usage: $0 ROOT [DOC]}" "${2:-docs/ARCHITECTURE.md}" ;;
esac
