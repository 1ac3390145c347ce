#!/bin/sh
# The PDDL reader on large generated files (the inputs of tests/model/pddl_scale_test.cpp, at the
# sizes of the hostile-input report): 202,500 :init atoms, a chain of 40,000 types, and a 14 MiB
# problem of 7.3 M bad atoms. Prints wall time and peak memory of `btforge check` for each.
# Usage: bench/planner/pddl_reader_scale.sh [BTFORGE] (default build/cli/btforge)
set -eu
BTFORGE=${1:-build/cli/btforge}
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
PY
for pair in "d.pddl init.pddl" "chain-d.pddl chain-p.pddl" "d.pddl many.pddl"; do
  set -- $pair
  /usr/bin/time -f "$1 $2: %e s, %M KB peak" "$BTFORGE" check "$DIR/$1" "$DIR/$2" >/dev/null 2>"$DIR/err" || true
  tail -n 2 "$DIR/err"
done
