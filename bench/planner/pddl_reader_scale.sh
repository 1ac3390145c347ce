#!/bin/sh
# The PDDL reader on large generated files (the inputs of tests/model/pddl_scale_test.cpp, at the
# sizes of the hostile-input report): 202,500 :init atoms, a chain of 40,000 types, and a 14 MiB
# problem of 7.3 M bad atoms; then 200k (at objI locJ) atoms of a logistics-like problem, one a
# line. Prints wall time and peak memory of `btforge check` for each (grounding included), then
# of the reader alone (bench_pddl_read: peak against the problem file's size).
# Usage: bench/planner/pddl_reader_scale.sh [BTFORGE [BENCH_PDDL_READ]]
#   (defaults build/cli/btforge, build/bench/planner/bench_pddl_read)
set -eu
BTFORGE=${1:-build/cli/btforge}
READ=${2:-build/bench/planner/bench_pddl_read}
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
python3 - "$DIR" <<'PY'
import sys
d = sys.argv[1]
open(d + "/d.pddl", "w").write(
    "(define (domain d) (:requirements :strips) (:predicates (pp ?x ?y) (q)) "
    "(:action a :parameters (?x ?y) :precondition (pp ?x ?y) :effect (q)))")
n = 450
objs = " ".join("o%d" % i for i in range(n))
atoms = " ".join("(pp o%d o%d)" % (i, j) for i in range(n) for j in range(n))
open(d + "/init.pddl", "w").write("(define (problem p) (:domain d) (:objects %s) (:init %s) (:goal (q)))" % (objs, atoms))
m = 40000
types = "t0 - object " + " ".join("t%d - t%d" % (i, i - 1) for i in range(1, m))
open(d + "/chain-d.pddl", "w").write(
    "(define (domain d) (:requirements :strips :typing) (:types %s) (:predicates (top ?x - t0) (q)) "
    "(:action a :parameters (?x - t%d) :precondition (top ?x) :effect (q)))" % (types, m - 1))
open(d + "/chain-p.pddl", "w").write(
    "(define (problem p) (:domain d) (:objects o - t%d) (:init (top o)) (:goal (q)))" % (m - 1))
open(d + "/many.pddl", "w").write("(define (problem p) (:domain d) (:objects o) (:init" + " a" * 7300000 + ") (:goal (q)))")
open(d + "/at-d.pddl", "w").write(
    "(define (domain logi) (:requirements :strips :typing) (:types obj loc) (:predicates (at ?o - obj ?l - loc) (done))"
    " (:action finish :parameters (?o - obj ?l - loc) :precondition (and (at ?o ?l) (done)) :effect (done)))")
with open(d + "/at-p.pddl", "w") as f:
    f.write("(define (problem p) (:domain logi)\n (:objects\n")
    f.writelines("  %s - obj\n" % " ".join("obj%d" % j for j in range(i, i + 10)) for i in range(0, 2000, 10))
    f.writelines("  %s - loc\n" % " ".join("loc%d" % j for j in range(i, i + 10)) for i in range(0, 100, 10))
    f.write(" )\n (:init\n")
    f.writelines("  (at obj%d loc%d)\n" % (i, j) for i in range(2000) for j in range(100))
    f.write(" )\n (:goal (done)))\n")
PY
for pair in "d.pddl init.pddl" "chain-d.pddl chain-p.pddl" "d.pddl many.pddl"; do
  set -- $pair
  /usr/bin/time -f "$1 $2: %e s, %M KB peak" "$BTFORGE" check "$DIR/$1" "$DIR/$2" >/dev/null 2>"$DIR/err" || true
  tail -n 2 "$DIR/err"
done
if [ -x "$READ" ]; then
  for pair in "d.pddl init.pddl" "d.pddl many.pddl" "at-d.pddl at-p.pddl"; do
    set -- $pair
    "$READ" "$DIR/$1" "$DIR/$2" | sed "s|$DIR/||g"
  done
fi
