#!/usr/bin/env bash
# The dependency rule of docs/ARCHITECTURE.md as a check over every C++ file: each #include "..."
# names a file of the repository (beside the including file or from the source root; <...> is for
# dependencies) and points into the including file's own folder or into a folder the table below
# allows for it. Every library exports the source root as its
# include directory, so a wrong-way include compiles and links; this check is what keeps the
# modules layered (tests and benchmarks included: a test of a module includes only what that
# module may include, and bench/ includes no test folder but tests/support/).
#
#   tests/dependency_rule.sh [ROOT]              check ROOT (default: this script's repository)
#   tests/dependency_rule.sh --self-test [ROOT]  plant a wrong-way include in a temporary copy of
#                                                each kind of folder and expect the check to fail
#
# A file belongs to the longest folder of the table that holds it (btforge/model/grounder/x.cpp is in
# model, btforge/sim/physics/x.cpp in btforge/sim/physics). A file in no folder of the table, or an include that
# resolves to one, fails the check, so a new folder has to be given its place here first.
set -uo pipefail

# folder: folders it may include besides itself (written out in full, not transitively).
# This table is the rule; docs/ARCHITECTURE.md "The dependency rule" quotes it.
read -r -d '' TABLE <<'EOF'
btforge/io:                
btforge/bt:                btforge/io
btforge/model:             btforge/bt btforge/io
btforge/sim:               btforge/model btforge/bt btforge/io
btforge/sim/physics:       btforge/sim btforge/model btforge/bt btforge/io
btforge/planner:           btforge/model btforge/bt btforge/io
btforge/replan:            btforge/planner btforge/sim btforge/model btforge/bt btforge/io
btforge/ga:                btforge/sim btforge/planner btforge/model btforge/bt btforge/io
btforge/ga/mpi:            btforge/ga btforge/sim btforge/planner btforge/model btforge/bt btforge/io
btforge/viewer:            btforge/sim/physics btforge/sim btforge/model btforge/bt btforge/io
cli:                       btforge/viewer btforge/ga btforge/ga/mpi btforge/replan btforge/planner btforge/sim/physics btforge/sim btforge/model btforge/bt btforge/io
fuzz:                      btforge/ga btforge/sim btforge/planner btforge/model btforge/bt btforge/io
examples:                  cli btforge/viewer btforge/ga btforge/ga/mpi btforge/replan btforge/planner btforge/sim/physics btforge/sim btforge/model btforge/bt btforge/io
tests/support:             btforge/bt
tests/sim_support:         btforge/sim btforge/model btforge/bt btforge/io
tests/common:              btforge/model btforge/bt btforge/io
tests/io:                  btforge/io tests/support
tests/bt:                  btforge/bt btforge/io tests/support
tests/model:               btforge/model btforge/bt btforge/io tests/bt tests/common tests/support
tests/sim:                 btforge/sim btforge/model btforge/bt btforge/io tests/bt tests/model tests/common tests/support
tests/planner:             btforge/planner btforge/model btforge/bt btforge/io tests/bt tests/model tests/common tests/support
tests/replan:              btforge/replan btforge/planner btforge/sim btforge/model btforge/bt btforge/io tests/planner tests/sim tests/sim_support tests/common tests/support
tests/physics:             btforge/sim/physics btforge/replan btforge/planner btforge/sim btforge/model btforge/bt btforge/io tests/common tests/support
tests/ga:                  btforge/ga btforge/sim btforge/planner btforge/model btforge/bt btforge/io tests/sim_support tests/common tests/support
tests/mpi:                 btforge/ga/mpi btforge/ga btforge/sim btforge/planner btforge/model btforge/bt btforge/io tests/ga tests/cli tests/common tests/support
tests/viewer:              btforge/viewer btforge/sim/physics btforge/sim btforge/model btforge/bt btforge/io tests/cli tests/common tests/support
tests/cli:                 cli btforge/viewer btforge/ga btforge/ga/mpi btforge/replan btforge/planner btforge/sim/physics btforge/sim btforge/model btforge/bt btforge/io tests/common tests/support
bench:                     btforge/sim btforge/model btforge/bt btforge/io tests/support
bench/planner:             btforge/planner btforge/model btforge/bt btforge/io tests/support
bench/grounding:           btforge/model btforge/bt btforge/io tests/support
bench/ga:                  btforge/ga btforge/sim/physics btforge/sim btforge/planner btforge/model btforge/bt btforge/io tests/support
bench/physics:             btforge/sim/physics btforge/replan btforge/planner btforge/sim btforge/model btforge/bt btforge/io tests/support
bench/conformance:         btforge/sim/physics btforge/ga btforge/sim btforge/planner btforge/model btforge/bt btforge/io tests/support
EOF
# tests/cli, tests/mpi and tests/viewer run the built commands as processes (tests/cli/run_cli.hpp):
# what they include of cli/ is its headers' declarations, and the command's whole stack is theirs.

declare -A ALLOWED
FOLDERS=()
while IFS= read -r line; do
  [ -z "$line" ] && continue
  folder=${line%%:*}
  read -r -a words <<<"${line#*:}"
  ALLOWED[$folder]=" ${words[*]} "
  FOLDERS+=("$folder")
done <<<"$TABLE"

# The folder of the table that holds the directory DIR (repository-relative), or nothing; memoised.
declare -A FOLDER_OF
folder_of_dir() {
  local dir=$1 best="" f
  if [ -n "${FOLDER_OF[$dir]+set}" ]; then
    REPLY=${FOLDER_OF[$dir]}
    return
  fi
  for f in "${FOLDERS[@]}"; do
    if [ "$dir" = "$f" ] || [[ "$dir" == "$f"/* ]]; then
      [ ${#f} -gt ${#best} ] && best=$f
    fi
  done
  FOLDER_OF[$dir]=$best
  REPLY=$best
}

# PATH with "." and ".." segments resolved, without touching the file system.
normalise() {
  local IFS=/ part out=()
  for part in $1; do
    case $part in
      '' | .) ;;
      ..) [ ${#out[@]} -gt 0 ] && unset 'out[${#out[@]}-1]' ;;
      *) out+=("$part") ;;
    esac
  done
  REPLY="${out[*]}"
}

sources() {
  find . \( -path ./build -o -path './build-*' -o -path ./.git \) -prune -o \
    -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sed 's|^\./||' | sort
}

check() {
  local root=$1 violations=0 checked=0 file dir from inc target to lineno rest
  cd "$root" || { echo "dependency_rule: cannot enter $root" >&2; return 2; }
  local -a files
  mapfile -t files < <(sources)
  for file in "${files[@]}"; do
    dir=${file%/*}
    [ "$dir" = "$file" ] && dir=""
    folder_of_dir "$dir"
    if [ -z "$REPLY" ]; then
      echo "$file: in no folder of the dependency table (tests/dependency_rule.sh)"
      violations=$((violations + 1))
    fi
    checked=$((checked + 1))
  done
  [ "$checked" -eq 0 ] && { echo "dependency_rule: no C++ file found under $root"; return 2; }
  local re='^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]+)"'
  while IFS= read -r rest; do
    file=${rest%%:*}
    rest=${rest#*:}
    lineno=${rest%%:*}
    rest=${rest#*:}
    [[ $rest =~ $re ]] || continue
    inc=${BASH_REMATCH[1]}
    dir=${file%/*}
    [ "$dir" = "$file" ] && dir=""
    # As the compiler looks: beside the including file first, then from the source root.
    if [ -n "$dir" ] && [ -f "$dir/$inc" ]; then
      normalise "$dir/$inc"
    elif [ -f "$inc" ]; then
      normalise "$inc"
    else
      # A quoted include names a file of the repository, beside the including file or from the
      # source root; anything else would be found through an include path this check cannot see.
      echo "$file:$lineno: \"$inc\" is neither beside $file nor under the source root (write it from the root)"
      violations=$((violations + 1))
      continue
    fi
    target=$REPLY
    folder_of_dir "$dir"
    from=$REPLY
    [ -z "$from" ] && continue  # reported above
    to=${target%/*}
    [ "$to" = "$target" ] && to=""
    folder_of_dir "$to"
    to=$REPLY
    if [ -z "$to" ]; then
      echo "$file:$lineno: includes \"$inc\" ($target), which is in no folder of the table"
      violations=$((violations + 1))
    elif [ "$to" != "$from" ] && [[ "${ALLOWED[$from]}" != *" $to "* ]]; then
      echo "$file:$lineno: $from may not include $to (\"$inc\"); $from may include:${ALLOWED[$from]% }"
      violations=$((violations + 1))
    fi
  done < <(printf '%s\0' "${files[@]}" | xargs -0 grep -HnE "$re" /dev/null)
  if [ "$violations" -gt 0 ]; then
    echo "dependency_rule: $violations include(s) against the rule in $checked file(s)"
    return 1
  fi
  echo "dependency_rule: $checked file(s), every include as the table allows"
  return 0
}

# Copies the sources (no build trees) of ROOT into a temporary directory, plants one wrong-way
# include per kind of folder (a library, a test, a benchmark) in turn, and expects each to fail;
# the untouched copy must pass.
self_test() {
  local root=$1 tmp status=0 plant file inc up n=0
  tmp=$(mktemp -d) || return 2
  trap 'rm -rf "$tmp"' RETURN
  (cd "$root" && sources | tar -cf - -T - | tar -xf - -C "$tmp") ||
    { echo "self-test: cannot copy $root"; return 2; }
  if ! check "$tmp" >/dev/null; then
    echo "self-test: the unchanged copy fails:"
    check "$tmp"
    return 1
  fi
  # folder that gets the include : folder it includes from. The files are picked in the copy (the
  # first .cpp of the one, the first .hpp of the other), so renames do not break the self-test.
  for plant in btforge/bt:btforge/sim btforge/model:btforge/planner btforge/planner:btforge/sim \
               btforge/sim:btforge/ga btforge/io:btforge/bt btforge/model/grounder:cli \
               btforge/sim/physics:btforge/viewer btforge/planner/search:btforge/sim/physics \
               btforge/ga:cli tests/planner:btforge/sim tests/bt:btforge/model tests/sim:tests/ga \
               bench/planner:tests/planner tests/planner:bench/planner; do
    file=$(cd "$tmp" && find "${plant%%:*}" -maxdepth 1 -name '*.cpp' 2>/dev/null | sort | head -n 1)
    inc=$(cd "$tmp" && find "${plant#*:}" -maxdepth 1 -name '*.hpp' 2>/dev/null | sort | head -n 1)
    if [ -z "$file" ] || [ -z "$inc" ]; then
      echo "self-test: no .cpp in ${plant%%:*} or no .hpp in ${plant#*:}; update the plants in tests/dependency_rule.sh"
      status=1
      continue
    fi
    # Every other plant is written relative to the including file, as "../sim/seed.hpp" would be.
    n=$((n + 1))
    if [ $((n % 2)) -eq 0 ]; then
      up=${file%/*}
      inc=$(sed -E 's|[^/]+|..|g' <<<"$up")/$inc
    fi
    cp "$tmp/$file" "$tmp/$file.orig"
    printf '#include "%s"\n' "$inc" >>"$tmp/$file"
    if check "$tmp" >/dev/null; then
      echo "self-test: a planted #include \"$inc\" in $file passed the check"
      status=1
    else
      echo "self-test: planted #include \"$inc\" in $file: rejected, as it must be"
    fi
    mv "$tmp/$file.orig" "$tmp/$file"
  done
  # A file in a folder the table does not know (a new module must be given its place first).
  mkdir -p "$tmp/newmodule" && printf '#include "btforge/bt/tree.hpp"\n' >"$tmp/newmodule/x.cpp"
  if check "$tmp" >/dev/null; then
    echo "self-test: a file in a folder missing from the table passed the check"
    status=1
  else
    echo "self-test: a file in a folder missing from the table: rejected, as it must be"
  fi
  rm -r "$tmp/newmodule"
  # A quoted include found only through an include path (the check cannot tell where it points).
  file=$(cd "$tmp" && find tests/planner -maxdepth 1 -name '*_test.cpp' | sort | head -n 1)
  cp "$tmp/$file" "$tmp/$file.orig"
  printf '#include "seed.hpp"\n' >>"$tmp/$file"
  if check "$tmp" >/dev/null; then
    echo "self-test: #include \"seed.hpp\" (found only through -I sim) in $file passed the check"
    status=1
  else
    echo "self-test: #include \"seed.hpp\" in $file, resolved only by an include path: rejected, as it must be"
  fi
  mv "$tmp/$file.orig" "$tmp/$file"
  [ "$status" -eq 0 ] && echo "self-test: every planted wrong-way include fails the check"
  return "$status"
}

here=$(cd "$(dirname "$0")/.." && pwd)
if [ "${1:-}" = "--self-test" ]; then
  self_test "$(realpath "${2:-$here}")"
else
  check "$(realpath "${1:-$here}")"
fi
