#!/usr/bin/env bash
# The rule of docs/ARCHITECTURE.md "Tables indexed by ids": a table is read by the id itself
# (bt::IdVector, an owner's accessor, bt::IdSpan, bt::to_index), never through a cast written at
# the subscript. This check greps every C++ file of the source tree for the cast forms of a
# subscript; --self-test plants one of each form in a copy and expects the check to fail.
#   tests/id_tables_rule.sh ROOT            check ROOT
#   tests/id_tables_rule.sh --self-test ROOT
set -uo pipefail

# The subscript forms: v[static_cast<std::size_t>(i)], v.at(static_cast<size_t>(i)), v[std::size_t(i)].
PATTERN='(\[|\.at\()[[:space:]]*(static_cast<(std::)?size_t>[[:space:]]*\(|(std::)?size_t[[:space:]]*\()'

sources() {
  find . \( -path ./build -o -path './build-*' -o -path ./.git \) -prune -o \
    -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sed 's|^\./||' | sort
}

check() {
  local root=$1 hits count
  cd "$root" || { echo "id_tables_rule: cannot enter $root" >&2; return 2; }
  local -a files
  mapfile -t files < <(sources)
  [ ${#files[@]} -eq 0 ] && { echo "id_tables_rule: no C++ file found under $root"; return 2; }
  hits=$(printf '%s\0' "${files[@]}" | xargs -0 grep -HnE "$PATTERN" /dev/null)
  if [ -n "$hits" ]; then
    count=$(wc -l <<<"$hits")
    printf '%s\n' "$hits" | sed 's/$/   <- read the table by the id (docs\/ARCHITECTURE.md "Tables indexed by ids")/'
    echo "id_tables_rule: $count subscript(s) through a cast in ${#files[@]} file(s)"
    return 1
  fi
  echo "id_tables_rule: ${#files[@]} file(s), every table read by its id"
  return 0
}

self_test() {
  local root=$1 tmp status=0 form file
  tmp=$(mktemp -d) || return 2
  trap 'rm -rf "$tmp"' RETURN
  (cd "$root" && sources | tar -cf - -T - | tar -xf - -C "$tmp") ||
    { echo "self-test: cannot copy $root"; return 2; }
  if ! (check "$tmp" >/dev/null); then
    echo "self-test: the unchanged copy fails:"
    (check "$tmp")
    return 1
  fi
  file=$(cd "$tmp" && find btforge -name '*.cpp' | sort | head -n 1)
  for form in 'x = v[static_cast<std::size_t>(i)];' 'x = v.at(static_cast<size_t>(i));' \
              'x = v[ std::size_t(i)];'; do
    cp "$tmp/$file" "$tmp/$file.orig"
    printf '%s\n' "$form" >>"$tmp/$file"
    if (check "$tmp" >/dev/null); then
      echo "self-test: a planted '$form' in $file was not caught"
      status=1
    fi
    mv "$tmp/$file.orig" "$tmp/$file"
  done
  [ $status -eq 0 ] && echo "id_tables_rule self-test: every planted subscript caught"
  return $status
}

case "${1:-}" in
  --self-test) self_test "${2:?usage: $0 --self-test ROOT}" ;;
  *) check "${1:?usage: $0 ROOT}" ;;
esac
