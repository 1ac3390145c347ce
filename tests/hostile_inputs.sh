#!/usr/bin/env bash
# Hostile inputs: every case runs btforge on something a careless or hostile user
# could give it and asserts the exit code, a piece of the message, and that no file changed
# except the outputs the case declares (a snapshot of the sandbox and of domains/ before and
# after: type, mode, size and content hash of every entry).
#   tests/hostile_inputs.sh BTFORGE_BINARY SOURCE_DIR [NAME_PART]
# With NAME_PART, only the cases whose name contains it run.
# Registered with CTest (tests/CMakeLists.txt), so part of `make test`. Never touches a real
# device: FIFOs are made in the sandbox.
set -u
BTFORGE=${1:?usage: hostile_inputs.sh BTFORGE_BINARY SOURCE_DIR}
SRC=${2:?usage: hostile_inputs.sh BTFORGE_BINARY SOURCE_DIR}
ONLY=${3:-}
BOX=$(mktemp -d "${TMPDIR:-/tmp}/btforge_hostile.XXXXXX")
trap 'rm -rf "$BOX"' EXIT
cd "$SRC" || exit 1
failures=0
cases=0

snapshot() {
  find "$BOX" "$SRC/domains" -mindepth 1 -printf '%p %y %m %s\n' | sort | while read -r path type mode size; do
    hash=-
    [ "$type" = f ] && hash=$(sha256sum "$path" | cut -c1-16)
    echo "$path $type $mode $size $hash"
  done
}

selected() { case "$1" in *"$ONLY"*) return 0 ;; *) return 1 ;; esac; }

# check NAME CODE MESSAGE OUTPUTS -- ARGS...: OUTPUTS is a space-separated list of paths the
# case may create or change (prefix match), or "none". With TERM_AFTER=SECONDS set, btforge gets
# a SIGTERM that long after its start and must have ended 2 s later.
check() {
  local name=$1 code=$2 message=$3 outputs=$4
  shift 5
  selected "$name" || return 0
  cases=$((cases + 1))
  local before after err got
  before=$(snapshot)
  if [ -n "${TERM_AFTER:-}" ]; then
    "$BTFORGE" "$@" 2>"$BOX/.stderr" >"$BOX/.stdout" </dev/null &
    local pid=$! waited=0
    sleep "$TERM_AFTER"
    kill -TERM "$pid" 2>/dev/null
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 20 ]; do
      sleep 0.1
      waited=$((waited + 1))
    done
    kill -0 "$pid" 2>/dev/null && { echo "FAIL $name: still running 2 s after SIGTERM"; kill -KILL "$pid"; }
    wait "$pid"
    got=$?
    err=$(cat "$BOX/.stderr")
    rm -f "$BOX/.stderr"
  else
    err=$(timeout 60 "$BTFORGE" "$@" 2>&1 >"$BOX/.stdout" </dev/null)
    got=$?
  fi
  rm -f "$BOX/.stdout"
  after=$(snapshot)
  local changed
  changed=$(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | cut -c3- | cut -d' ' -f1 | sort -u)
  if [ "$outputs" != none ]; then
    for o in $outputs; do changed=$(echo "$changed" | grep -v "^$o" || true); done
  fi
  local ok=1
  [ "$got" = "$code" ] || { echo "FAIL $name: exit $got, expected $code"; ok=0; }
  case "$err" in *"$message"*) ;; *) echo "FAIL $name: message lacks '$message'; got: ${err:0:300}"; ok=0 ;; esac
  [ -z "$changed" ] || { echo "FAIL $name: files changed outside its outputs: $changed"; ok=0; }
  [ "$ok" = 1 ] && echo "ok   $name" || failures=$((failures + 1))
}

D=domains/tower3.yaml
cp "$D" "$BOX/domain.yaml"
"$BTFORGE" plan "$D" --format genome -o "$BOX/tree.genome" 2>/dev/null
mkfifo "$BOX/fifo"
mkdir "$BOX/dir"
ln -s domain.yaml "$BOX/link-to-domain.xml"
ln -s domain.yaml "$BOX/link-to-domain.jsonl"
ln -s "$BOX/nowhere" "$BOX/dangling.xml"
printf 'x%.0s' $(seq 5000) >"$BOX/long.genome"
printf 's( \033[2J\033[H )' >"$BOX/escape.genome"
head -c $((17 << 20)) /dev/zero | tr '\0' '(' >"$BOX/parens.genome"
{ cat "$D"; printf '\n---\ndomain: second\n'; } >"$BOX/two-documents.yaml"
sed 's/^domain: .*/domain: ware\x00house/' "$D" >"$BOX/nul.yaml"

# 1-3: output paths
cat "$BOX/fifo" >/dev/null &
reader=$!
check "-o FIFO is written through" 0 "" none -- plan "$D" --format genome -o "$BOX/fifo"
# A btforge that replaced the FIFO never opened it: the reader would wait for ever.
sleep 0.2
kill "$reader" 2>/dev/null
wait "$reader" 2>/dev/null
[ -p "$BOX/fifo" ] || { echo "FAIL the FIFO is no longer a FIFO"; failures=$((failures + 1)); }
check "-o directory" 2 "is a directory" none -- plan "$D" --format genome -o "$BOX/dir"
check "-o the domain" 2 "is an input of this run" none -- plan "$BOX/domain.yaml" -o "$BOX/domain.yaml"
check "-o a link to the domain" 2 "is an input of this run" none -- plan "$BOX/domain.yaml" --format xml -o "$BOX/link-to-domain.xml"
check "-o a dangling link" 2 "symbolic link to nothing" none -- plan "$D" --format xml -o "$BOX/dangling.xml"
check "show -o its own tree" 2 "is an input of this run" none -- show "$D" --tree "$BOX/tree.genome" --format xml -o "$BOX/tree.genome"
check "--trace onto the domain" 2 "is an input of this run" none -- run "$BOX/domain.yaml" --trace "$BOX/link-to-domain.jsonl"
rm -f "$SRC/-"
check "-o - is stdout" 0 "" none -- plan "$D" --format genome -o -
[ ! -e "$SRC/-" ] || { echo "FAIL -o - wrote a file named -"; rm -f "$SRC/-"; failures=$((failures + 1)); }
# 4-7: run directories and checkpoints. A refused evolve still takes the directory's lock for a
# moment (run.lock then holds its pid): that file is the run's own, nothing else may change.
check "evolve --out new" 0 "" "$BOX/run" -- evolve "$D" --generations 3 --out "$BOX/run"
check "evolve --out over a run" 2 "holds a run already" "$BOX/run/run.lock" -- evolve "$D" --generations 3 --out "$BOX/run"
check "--resume with another seed" 2 "--seed 5 contradicts the run" "$BOX/run/run.lock" -- evolve "$D" --resume "$BOX/run" --seed 5
check "--resume fewer generations" 2 "is below the 3 generation(s)" "$BOX/run/run.lock" -- evolve "$D" --resume "$BOX/run" --generations 2
[ -f "$BOX/run/checkpoint.json" ] && sed -i 's/"wall_seconds":\([0-9]\)/"wall_seconds":9\1/' "$BOX/run/checkpoint.json"
check "--resume an edited checkpoint" 2 "checkpoint damaged" "$BOX/run/run.lock" -- evolve "$D" --resume "$BOX/run"
# 10: inputs
check "domain /dev/zero" 2 "input limit" none -- check /dev/zero
check "--tree /dev/zero" 2 "input limit" none -- run "$D" --tree /dev/zero
check "a 17 MiB run of (" 2 "input limit" none -- run "$D" --tree "$BOX/parens.genome"
check "a 17 MiB run of ( under a raised cap" 2 "unexpected character '('" none -- run "$D" --max-input-mb 32 --tree "$BOX/parens.genome"
check "a 5000-character token" 2 "xxxxxxxx...'" none -- run "$D" --tree "$BOX/long.genome"
check "terminal escapes in a token" 2 "\\x1b" none -- run "$D" --tree "$BOX/escape.genome"
check "a directory as domain" 2 "is a directory, not a file" none -- check "$BOX/dir"
# Refused by name: opening a FIFO for reading waits for a writer.
check "a FIFO as domain" 2 "is a named pipe (FIFO), not a regular file" none -- check "$BOX/fifo"
check "a dangling link as domain" 2 "is a symbolic link to nothing" none -- check "$BOX/dangling.xml"
ln -s dir "$BOX/link-to-dir.yaml"
check "a link to a directory as domain" 2 "is a symbolic link to a directory ('dir')" none -- check "$BOX/link-to-dir.yaml"
check "a status file as domain stops early" 2 "not a btforge domain?" none -- check /proc/self/status
check "two YAML documents" 2 "this is document 2" none -- check "$BOX/two-documents.yaml"
# yaml-cpp reads a NUL as an escape ("unknown escape character: h"): named at its place instead.
check "a NUL byte in a YAML domain" 2 "NUL byte (\\x00) in 'ware\\x00house'" none -- check "$BOX/nul.yaml"
check "a PNG as domain" 2 "binary content (a PNG image), not a text file" none -- check docs/tower3_plan.png
# 11-12: flags
check "--episodes 1e23" 2 "--episodes must be a whole number" none -- run "$D" --episodes 1e23
check "--drop nan" 2 "--drop must be a probability" none -- run "$D" --drop nan
check "--seed -1" 2 "--seed must be a whole number" none -- run "$D" --seed -1
check "--max-seconds -1" 2 "--max-seconds must be a positive number" none -- plan "$D" --max-seconds -1
check "--mpi-timeout nan" 2 "--mpi-timeout must be a positive number" none -- evolve "$D" --mpi-timeout nan

# compare, convert and run files.
# 1: a domain name is a name; nothing from it reaches gnuplot, report.md or the terminal raw.
sed 's/^domain: tower3$/domain: "gp\\n!touch PWNED\\n#"/' "$D" >"$BOX/gp-name.yaml"
check "compare: a domain name with a newline and a gnuplot shell line" 2 "invalid domain name 'gp\\x0a!touch PWNED" none -- compare "$BOX/gp-name.yaml" --runs 1 --generations 2 --episodes 2 --out "$BOX/c1"
sed 's/^domain: tower3$/domain: "\\e[2J<\/script>"/' "$D" >"$BOX/esc-name.yaml"
check "check: a domain name with ESC and </script>" 2 "invalid domain name '\\x1b[2J</script>'" none -- check "$BOX/esc-name.yaml"
# 2: gnuplot's pictures are drawn in a private directory and moved into place by io's rules, so a
# link planted at a fixed temporary name (DIR/.cost_vs_episodes.png.tmp) redirects nothing.
mkdir "$BOX/c2"
echo precious >"$BOX/victim"
ln -s ../victim "$BOX/c2/.cost_vs_episodes.png.tmp"
ln -s ../victim "$BOX/c2/.cost_vs_episodes.svg.tmp"
check "compare: links planted at the pictures' temporary names" 0 "" "$BOX/c2/" -- compare "$D" --runs 1 --generations 2 --episodes 2 --out "$BOX/c2"
if selected "compare: links planted"; then
  for f in cost_vs_episodes.png cost_vs_episodes.svg; do
    [ -f "$BOX/c2/$f" ] && [ ! -L "$BOX/c2/$f" ] || { echo "FAIL $f is not a regular file"; failures=$((failures + 1)); }
  done
  ls -A "$BOX/c2" | grep -q '^\.cost_vs_episodes\.tmp-' && { echo "FAIL compare left its private directory"; failures=$((failures + 1)); }
fi
# 5: convert writes over neither of its inputs, by name or through a link.
cp domains/pddl/door-domain.pddl "$BOX/d.pddl"
cp domains/pddl/door-problem.pddl "$BOX/p.pddl"
ln -s p.pddl "$BOX/link-to-problem.yaml"
check "convert -o its domain" 2 "is an input of this run" none -- convert "$BOX/d.pddl" "$BOX/p.pddl" -o "$BOX/d.pddl"
check "convert -o a link to its problem" 2 "is an input of this run" none -- convert "$BOX/d.pddl" "$BOX/p.pddl" -o "$BOX/link-to-problem.yaml"
check "convert -o a directory" 2 "is a directory" none -- convert "$BOX/d.pddl" "$BOX/p.pddl" -o "$BOX/dir"
# The input names go into the YAML's header comment: a carriage return there would end it.
cp "$BOX/d.pddl" "$BOX/cr"$'\r'"ga: {bogus: 1}"$'\r'".pddl"
check "convert: a CR in an input's name" 0 "" "$BOX/cr.yaml" -- convert "$BOX/cr"$'\r'"ga: {bogus: 1}"$'\r'".pddl" "$BOX/p.pddl" -o "$BOX/cr.yaml"

# The PDDL reader on big and hostile problems: 100k bad atoms give a bounded error list, not
# 100k lines; a 4.6 MB :init of 200k atoms over 100k objects is read (it took over 120 s when
# the duplicate check was linear; the case's 60 s timeout is only a hang guard); a token with an
# ESC sequence is shown escaped, never raw.
# door_problem N OBJECTS FORMAT > FILE: the door problem with N more atoms printf(FORMAT, i, i) in
# :init, and objects c1..cN when OBJECTS is 1 (awk prints them piece by piece: no huge argument).
door_problem() {
  awk -v n="$1" -v objs="$2" -v fmt="$3" '
    objs && index($0, "cup - item") { sub(/cup - item/, "cup"); printf "%s", $0; for (i = 1; i <= n; i++) printf " c%d", i; print " - item"; next }
    index($0, "(hand-free))") { sub(/\(hand-free\)\)/, "(hand-free)"); printf "%s", $0; for (i = 1; i <= n; i++) printf " " fmt, i, i; print ")"; next }
    { print }' domains/pddl/door-problem.pddl
}
door_problem 100000 0 "(no-such-predicate c%d)" >"$BOX/bad-atoms.pddl"
check "check: 100k bad PDDL atoms give a bounded error list" 2 "... and 99900 more errors" none -- \
  check domains/pddl/door-domain.pddl "$BOX/bad-atoms.pddl"
door_problem 100000 1 "(item-in c%d hall) (carrying c%d)" >"$BOX/many-atoms.pddl"
check "check: a PDDL :init of 200k atoms is read" 0 "" none -- \
  check domains/pddl/door-domain.pddl "$BOX/many-atoms.pddl"
# A 14 MiB problem of 7.3 M one-letter atoms is read in a small multiple of its size: under a
# 256 MiB address-space limit it gives its bounded error list (a tree of s-expressions with a node object per atom
# would take 826 MB and end in std::bad_alloc). Skipped where the binary cannot start under the limit
# (a sanitizer build reserves terabytes of address space).
printf '#!/bin/sh\nulimit -v 262144 || exit 99\nexec "%s" "$@"\n' "$BTFORGE" >"$BOX/limited-btforge"
chmod +x "$BOX/limited-btforge"
printf '(define (domain d) (:requirements :strips) (:predicates (q)) (:action a :parameters () :precondition (q) :effect (q)))' >"$BOX/q-domain.pddl"
{
  printf '(define (problem p) (:domain d) (:objects o) (:init'
  yes ' a' | head -n 7300000 | tr -d '\n'
  printf ') (:goal (q)))'
} >"$BOX/many-letters.pddl"
if "$BOX/limited-btforge" --version >/dev/null 2>&1; then
  BTFORGE="$BOX/limited-btforge" check "check: a 14 MiB PDDL :init of 7.3 M atoms under a 256 MiB limit" 2 \
    "... and 7299900 more errors" none -- check "$BOX/q-domain.pddl" "$BOX/many-letters.pddl"
fi
door_problem 1 0 "(no"$'\e'"[2Jsuch)" >"$BOX/esc-token.pddl"
check "check: an ESC in a PDDL token is shown escaped" 2 "'no\\x1b[2jsuch'" none -- \
  check domains/pddl/door-domain.pddl "$BOX/esc-token.pddl"
if selected "convert: a CR"; then
  grep -q $'\r' "$BOX/cr.yaml" && { echo "FAIL a carriage return reached the converted YAML"; failures=$((failures + 1)); }
  "$BTFORGE" check "$BOX/cr.yaml" >/dev/null 2>&1 || { echo "FAIL the converted YAML does not check"; failures=$((failures + 1)); }
fi
# 4: compare stops on SIGTERM while it evaluates (a million episodes per tree) and in its GA,
# with exit 130 and nothing written but the directory.
TERM_AFTER=3 check "compare: SIGTERM while evaluating" 130 "nothing written" "$BOX/c4" -- compare "$D" --runs 1 --generations 1 --population 2 --episodes 1000000 --threads 1 --out "$BOX/c4"
TERM_AFTER=3 check "compare: SIGTERM in the GA" 130 "interrupted in" "$BOX/c4" -- compare "$D" --runs 1 --generations 10000000 --population 2 --threads 1 --out "$BOX/c4"
written=$(ls -A "$BOX/c4" 2>/dev/null | grep -vx run.lock)
selected "compare: SIGTERM" && [ -n "$written" ] && { echo "FAIL an interrupted compare wrote files: $written"; failures=$((failures + 1)); }
# s12 H1: a tree that acts for ever runs its whole --max-ticks (up to a billion); a SIGTERM cuts the
# episode where it is, in run and in the GA's symbolic episodes, and nothing grows with its ticks.
cat >"$BOX/toggle.yaml" <<'YAML'
domain: toggle
types:
  lamp: [l1]
predicates:
  on: [lamp]
  touched: []
actions:
  flip:
    params: {x: lamp}
    add: [touched]
    when:
      - {if: [not on(x)], add: [on(x)]}
      - {if: [on(x)], del: [on(x)]}
init: []
goal: [not on(l1), touched]
ga: {max_ticks: 1000000000, elites: 1, crossovers: 1, mutations: 2, generations: 1000, episodes: 1, until: goal}
YAML
TOGGLING='s( f( s( on(l1) flip(l1) ) s( !on(l1) flip.2(l1) ) ) on(l1) !on(l1) )'
TERM_AFTER=3 check "run: SIGTERM in an episode of a billion ticks" 130 "interrupted after 0 of 1" none -- \
  run "$BOX/toggle.yaml" --genome "$TOGGLING" --max-ticks 1000000000 --episodes 1
TERM_AFTER=3 check "evolve: SIGTERM in a GA episode of a billion ticks" 130 "interrupted" "$BOX/ev-toggle" -- \
  evolve "$BOX/toggle.yaml" --from random --seed 4 --held-out 1 --out "$BOX/ev-toggle" -q
# 3: compare locks --out as evolve does; a second one on the directory is refused up front.
mkdir -p "$BOX/c3"
flock -n "$BOX/c3/run.lock" sleep 30 &
holder=$!
sleep 0.3
check "compare: --out in use" 2 "is in use by another btforge process" "$BOX/c3/run.lock" -- compare "$D" --runs 1 --generations 2 --episodes 2 --out "$BOX/c3"
kill "$holder" 2>/dev/null
wait "$holder" 2>/dev/null
# 10: --resume R --out R/ --force is the same directory: the run is continued, not deleted.
"$BTFORGE" evolve "$D" --generations 3 --out "$BOX/r10" >/dev/null 2>&1
check "evolve --resume R --out R/ --force" 0 "" "$BOX/r10/" -- evolve "$D" --resume "$BOX/r10" --out "$BOX/r10/" --force --generations 4
if selected "evolve --resume R --out R/"; then
  rows=$(($(wc -l <"$BOX/r10/generations.csv") - 1))
  [ "$rows" = 4 ] || { echo "FAIL the resumed run has $rows generation rows, not 4"; failures=$((failures + 1)); }
fi
# 7: a ga: section's numbers have their flags' bounds (--population is at most 100000).
{ cat "$D"; printf 'ga:\n  population: 100000000\n'; } >"$BOX/ga-population.yaml"
check "evolve: ga: population 1e8" 2 "ga.population must be an integer from 2 to 100000" none -- evolve "$BOX/ga-population.yaml" --generations 2
check "compare: ga: population 1e8" 2 "ga-population.yaml:$(($(wc -l <"$D") + 2)):15: error: ga.population must be" none -- compare "$BOX/ga-population.yaml" --out "$BOX/c7"
# A refused domain or ga: section leaves no run directory (and no run.lock) behind.
{ cat "$D"; printf 'bogus_section: 1\n'; } >"$BOX/bad-section.yaml"
check "evolve --out with a bad domain" 2 "bogus_section" none -- evolve "$BOX/bad-section.yaml" --generations 2 --out "$BOX/bad-run"
check "evolve --out with a bad ga: section" 2 "ga.population must be" none -- evolve "$BOX/ga-population.yaml" --generations 2 --out "$BOX/bad-run"
# 9: check reads the ga: section as evolve does.
{ cat "$D"; printf 'ga: {p_add: 7, bogus: 1}\n'; } >"$BOX/ga-bogus.yaml"
{ cat "$D"; printf 'ga: {[a]: 1}\n'; } >"$BOX/ga-list-key.yaml"
check "check: ga: p_add 7" 2 "ga.p_add must be a probability" none -- check "$BOX/ga-bogus.yaml"
check "check: ga: an unknown key" 2 "unknown ga parameter 'bogus'" none -- check "$BOX/ga-bogus.yaml"
check "check: ga: a list as key" 2 "ga-list-key.yaml:$(($(wc -l <"$D") + 1)):6: error: a ga: key is a parameter name, not a list" none -- check "$BOX/ga-list-key.yaml"
check "evolve: ga: a list as key" 2 "a ga: key is a parameter name" none -- evolve "$BOX/ga-list-key.yaml" --generations 2
# 12: --record onto a directory is refused before any episode runs.
mkdir "$BOX/page.html"
check "run --record a directory" 2 "page.html is a directory" none -- run "$D" --record "$BOX/page.html"
# docs/user-guide.md says --record takes --trace or --replan but not both: the refusal comes
# before any episode, so neither the page nor the trace is written.
check "run --record --trace --replan" 2 "cannot be combined with --replan" none -- run "$D" --record "$BOX/both.html" --trace "$BOX/both.jsonl" --replan
check "run --record --replan" 0 "" "$BOX/replan.html" -- run "$D" --record "$BOX/replan.html" --replan
# 13: numbers as text, decimal only: no blanks, no hexadecimal, no underflow to 0.
check "show --depth ' 5'" 2 "--depth must be a whole number" none -- show "$D" --depth " 5"
check "show --depth 0x10" 2 "--depth must be a whole number" none -- show "$D" --depth 0x10
check "--action-failure 0x1p-1" 2 "--action-failure must be a probability" none -- run "$D" --action-failure 0x1p-1
check "--action-failure ' 0.5'" 2 "--action-failure must be a probability" none -- run "$D" --action-failure " 0.5"
check "--action-failure 1e-400" 2 "--action-failure must be a probability" none -- run "$D" --action-failure 1e-400
# 14: evolve and compare take run's disturbance flags (cli/worlds.hpp): the same check, the same
# message, refused before a run directory is made.
check "evolve --drop nan" 2 "--drop must be a probability" none -- evolve "$D" --drop nan --out "$BOX/ev-nan"
check "compare --knock 2" 2 "--knock must be a probability" none -- compare "$D" --knock 2 --out "$BOX/cmp-knock"
check "compare --action-failure 0x1p-1" 2 "--action-failure must be a probability" none -- compare "$D" --action-failure 0x1p-1 --out "$BOX/cmp-hex"
check "evolve --drop in the symbolic world" 2 "drops and knocks need --world physics" none -- evolve "$D" --drop 0.2 --out "$BOX/ev-drop"
check "compare --knock in the symbolic world" 2 "drops and knocks need --world physics" none -- compare "$D" --knock 0.1 --out "$BOX/cmp-drop"
check "evolve --world nowhere" 2 "unknown world 'nowhere'" none -- evolve "$D" --world nowhere --out "$BOX/ev-world"
# 15: the "did you mean" for a leaf: the argument the template does not take and the leaf with the
# same arguments, not another template; a wrong-case object gets its own spelling.
check "a leaf with an argument of the wrong type" 2 "place takes no 'table' as argument 2 (s); did you mean 'place_on_table(red,table)'?" none -- run "$D" --genome "s( place(red,table) )"
printf '<root BTCPP_format="4">\n<BehaviorTree ID="Main">\n<Pick x="GREEN" s="table"/>\n</BehaviorTree>\n</root>\n' >"$BOX/case.xml"
check "an XML port in the wrong case" 2 "did you mean 'pick(green,table)'?" none -- run "$D" --tree "$BOX/case.xml"
# 16: a tree written over the default input limit says how to read it back.
{ printf 's( '; for _ in $(seq 600); do printf 'hand_empty %.0s' $(seq 1000); done; printf ')\n'; } >"$BOX/huge.genome"
check "a written tree over the input limit" 0 "default input limit: read it back with --max-input-mb" "$BOX/huge.xml" -- show "$D" --tree "$BOX/huge.genome" --format xml -o "$BOX/huge.xml"
rm -f "$BOX/huge.genome" "$BOX/huge.xml"
# 17: Graphviz's own warnings on a large picture carry btforge's prefix.
{ for _ in $(seq 999); do printf 's( '; done; printf 'hand_empty '; for _ in $(seq 999); do printf ') '; done; echo; } >"$BOX/deep.genome"
if command -v dot >/dev/null; then
  check "dot's warning is prefixed" 0 "btforge: warning: dot: graph is too large" "$BOX/deep.png" -- show "$D" --tree "$BOX/deep.genome" --format png -o "$BOX/deep.png"
fi
rm -f "$BOX/deep.genome" "$BOX/deep.png"

# 18 (s13): conditions decided whatever the state. A goal that grounds to no literal holds in
# init: the empty plan, exit 0, in plan, run and a converted file alike.
printf '(define (domain e) (:types thing ghost)\n(:predicates (done ?t - thing) (scared ?g - ghost))\n(:action finish :parameters (?t - thing) :effect (done ?t)))\n' >"$BOX/e-domain.pddl"
printf '(define (problem e1) (:domain e) (:objects t1 t2 - thing)\n(:init)\n(:goal (forall (?g - ghost) (scared ?g))))\n' >"$BOX/e-vacuous.pddl"
printf '(define (problem e2) (:domain e) (:objects t1 t2 - thing)\n(:init)\n(:goal (and (= t1 t1) (not (= t1 t2)))))\n' >"$BOX/e-eqtrue.pddl"
printf '(define (problem e3) (:domain e) (:objects t1 t2 - thing)\n(:init)\n(:goal (and (done t1) (= t1 t2))))\n' >"$BOX/e-eqfalse.pddl"
check "s13 plan a vacuous goal" 0 "executes 0 actions from init, cost 0" none -- plan "$BOX/e-domain.pddl" "$BOX/e-vacuous.pddl" --format plan
check "s13 run a vacuous goal" 0 "" none -- run "$BOX/e-domain.pddl" "$BOX/e-vacuous.pddl" --episodes 1
check "s13 plan a goal of true equalities" 0 "executes 0 actions from init, cost 0" none -- plan "$BOX/e-domain.pddl" "$BOX/e-eqtrue.pddl" --format plan
check "s13 convert a vacuous goal" 0 "" "$BOX/e-vacuous.yaml" -- convert "$BOX/e-domain.pddl" "$BOX/e-vacuous.pddl" -o "$BOX/e-vacuous.yaml"
check "s13 plan the converted vacuous goal" 0 "executes 0 actions from init, cost 0" none -- plan "$BOX/e-vacuous.yaml" --format plan
check "s13 a false equality in a plain goal" 3 "3:24: warning: the goal can never hold: (= t1 t2) at 3:24 is false" none -- plan "$BOX/e-domain.pddl" "$BOX/e-eqfalse.pddl"
# A false ground (in)equality in a precondition: the action never applies.
printf '(define (domain g) (:constants l1 l2 - object)\n(:predicates (power) (lit))\n(:action generator :parameters () :precondition (= l1 l2) :effect (power))\n(:action light :parameters () :precondition (power) :effect (lit)))\n' >"$BOX/g-domain.pddl"
printf '(define (problem g1) (:domain g)\n(:init)\n(:goal (lit)))\n' >"$BOX/g-p1.pddl"
check "s13 a false (= l1 l2) in a precondition" 3 "3:50: warning: action 'generator' can never apply: its precondition (= l1 l2) is false" none -- plan "$BOX/g-domain.pddl" "$BOX/g-p1.pddl"
printf 'domain: y\ntypes:\n  room: [ra, rb]\npredicates:\n  reported: []\nactions:\n  report:\n    pre: [ra != ra]\n    add: [reported]\ninit: []\ngoal: [reported]\n' >"$BOX/y-neq.yaml"
check "s13 a false ra != ra in a YAML pre" 3 "8:11: warning: action 'report' can never apply: its precondition ra != ra is false" none -- plan "$BOX/y-neq.yaml"

printf '(define (problem g2) (:domain g)\n(:init)\n(:goal (or (lit) (power))))\n' >"$BOX/g-p2.pddl"
check "s13 an unreachable or goal is the goal" 0 "3:9: warning: the goal can never hold: none of its disjuncts can be reached from init (a disjunct needs lit; a disjunct needs power)" none -- check "$BOX/g-domain.pddl" "$BOX/g-p2.pddl"
printf 'domain: w\ntypes:\n  room: [ra, rb]\npredicates:\n  dusty: [room]\nactions:\n  sweep:\n    params: {x: room}\n    del: [dusty(x)]\n    when:\n      - {if: [dusty(x)]}\ninit: [dusty(ra)]\ngoal: [not dusty(ra)]\n' >"$BOX/w-idle.yaml"
check "s13 a when item without effects" 0 "11:9: warning: a conditional effect of action 'sweep' has no add or del: it does nothing" none -- check "$BOX/w-idle.yaml"
printf '(define (domain w) (:requirements :adl) (:types room)\n(:predicates (dusty ?r - room))\n(:action sweep :parameters (?x - room) :effect (and (not (dusty ?x)) (when (dusty ?x) (and)))))\n' >"$BOX/w-idle-domain.pddl"
printf '(define (problem w1) (:domain w) (:objects ra - room)\n(:init (dusty ra))\n(:goal (not (dusty ra))))\n' >"$BOX/w-idle-p.pddl"
check "s14 a PDDL when without effects" 0 "3:71: warning: a conditional effect of action 'sweep' has no add or del: it does nothing" none -- check "$BOX/w-idle-domain.pddl" "$BOX/w-idle-p.pddl"
printf 'domain: q\ntypes:\n  room: [ra, rb]\npredicates:\n  dusty: [room]\nactions:\n  sweep:\n    params: {x: room}\n    del: [dusty(x)]\ninit: [dusty(ra)]\ngoal: [{forall: {q: room}, pre: [not dusty(q)]}]\n' >"$BOX/q-goal.yaml"
check "s13 a quantified YAML goal" 2 "11:9: error: quantified goals are not supported in YAML goals" none -- check "$BOX/q-goal.yaml"

# 19 (s14): a physics: section check refuses is refused by every command that runs the domain, in
# the symbolic world too (it would take one tick per action instead of the scene's skills), with
# check's message, before a run directory is made.
# (A build without the physics world reads no physics: section, so it has nothing to refuse.)
if "$BTFORGE" run "$D" --world physics --episodes 1 --max-ticks 1 >/dev/null 2>&1; then
  sed 's/green: {start: \[0.10, 0.0, 0\]}/green: {start: [0.05, 0.0866, 0]}/' "$D" >"$BOX/same-start.yaml"
  check "s14 check: two bricks at one start" 2 "overlap at the start" none -- check "$BOX/same-start.yaml"
  check "s14 run: two bricks at one start" 2 "overlap at the start" none -- run "$BOX/same-start.yaml" --episodes 1
  check "s14 evolve: two bricks at one start" 2 "overlap at the start" none -- evolve "$BOX/same-start.yaml" --generations 1 --out "$BOX/ev-same-start"
  check "s14 compare: two bricks at one start" 2 "overlap at the start" none -- compare "$BOX/same-start.yaml" --runs 1 --generations 1 --out "$BOX/cmp-same-start"
fi

# 19b (s15): the commands that only read the domain refuse it too, plan in the lean front
# included (a tree planned from it would meet the error only at run), and a pose that is not
# three numbers is refused at its line and column by each.
if "$BTFORGE" run "$D" --world physics --episodes 1 --max-ticks 1 >/dev/null 2>&1; then
  sed 's/green: {start: \[0.10, 0.0, 0\]}/green: {start: [0.05, 0.0866, 0]}/' "$D" >"$BOX/same-start.yaml"
  check "s15 plan: two bricks at one start" 2 "overlap at the start" none -- plan "$BOX/same-start.yaml"
  check "s15 plan --format dot: two bricks at one start" 2 "overlap at the start" none -- plan "$BOX/same-start.yaml" --format dot
  check "s15 plan -o: two bricks at one start" 2 "overlap at the start" none -- plan "$BOX/same-start.yaml" -o "$BOX/same-start.genome"
  check "s15 show: two bricks at one start" 2 "overlap at the start" none -- show "$BOX/same-start.yaml"
  rm -f "$BOX/same-start.yaml"
  sed 's/green: {start: \[0.10, 0.0, 0\]}/green: {start: [0.10, 0.0]}/' "$D" >"$BOX/short-pose.yaml"
  check "s15 check: a start of two numbers" 2 "short-pose.yaml:53:20: error: physics.bricks.green.start must be a list of 3 numbers" none -- check "$BOX/short-pose.yaml"
  check "s15 plan: a start of two numbers" 2 "short-pose.yaml:53:20: error: physics.bricks.green.start must be a list of 3 numbers" none -- plan "$BOX/short-pose.yaml" --json
  rm -f "$BOX/short-pose.yaml"
fi

# 20: the lean btforge copied alone (no btforge-full beside it) still answers --version and
# --help itself (the first things a user runs to check an install), and names what is missing.
mkdir "$BOX/lean"
cp "$BTFORGE" "$BOX/lean/btforge"
BTFORGE="$BOX/lean/btforge" check "lean alone: --version" 0 "" none -- --version
BTFORGE="$BOX/lean/btforge" check "lean alone: --help" 0 "" none -- --help
[ -e "$(dirname "$BTFORGE")/btforge-full" ] &&
  BTFORGE="$BOX/lean/btforge" check "lean alone: check needs btforge-full" 1 "btforge-full, which could not be started" none -- check "$D"

echo "$((cases - failures))/$cases hostile-input cases passed"
[ "$failures" = 0 ]
