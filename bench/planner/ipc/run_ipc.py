#!/usr/bin/env python3
"""The IPC benchmark: `btforge plan --format plan` over public IPC instances,
each plan replayed by validate.py (this folder) on the original PDDL.

The instances are aibasel/downward-benchmarks, read from a local copy (never
from the repository, never a build or test dependency), e.g. extracted with
    git -C MIRROR archive HEAD | tar -x -C /work/ipc
(or file by file with `git show HEAD:path` where the archive is incomplete).

Each run gets a CPU limit (RLIMIT_CPU, plus btforge's own --max-seconds set
to the same) and an address-space limit; CPU is the whole process's user +
system time from wait4. With --fd DIR, Fast Downward's LAMA-first
(`fast-downward.py --alias lama-first`, translator included) runs on the same
instance under the same limits, and its plan goes through the same validator.

    run_ipc.py --btforge build/cli/btforge --suite costs --per-domain 10
    run_ipc.py --btforge ... --domains mystery,mprime --per-domain 0   (0 = all)
"""
import argparse
import csv
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validate  # noqa: E402

# The 230-instance STRIPS set: the first N problems (natural order) of each folder.
STRIPS230 = [("gripper", 20), ("logistics00", 24), ("miconic", 20), ("depot", 15),
             ("driverlog", 20), ("zenotravel", 20), ("satellite", 20), ("rovers", 20),
             ("blocks", 26), ("visitall-opt11-strips", 10), ("visitall-sat11-strips", 5),
             ("storage", 10), ("tpp", 10), ("freecell", 10)]
# STRIPS domains with action costs (:action-costs, :metric minimize (total-cost)).
COSTS = ["elevators-sat08-strips", "parcprinter-08-strips", "woodworking-sat08-strips",
         "scanalyzer-08-strips", "sokoban-sat08-strips", "transport-sat08-strips",
         "pegsol-08-strips", "openstacks-sat08-strips", "barman-sat11-strips",
         "floortile-sat11-strips", "nomystery-sat11-strips", "parking-sat11-strips"
         ]


def natural_key(name):
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def problems(folder):
    names = [n for n in os.listdir(folder)
             if n.endswith(".pddl") and "domain" not in n]
    return sorted(names, key=natural_key)


def domain_for(folder, problem):
    """Fast Downward's driver rule for finding a problem's domain file."""
    for cand in ("domain.pddl", problem[:3] + "-domain.pddl", "domain_" + problem,
                 "domain-" + problem):
        path = os.path.join(folder, cand)
        if os.path.exists(path):
            return path
    return None


def limits(cpu, mem_mb):
    def apply():
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 2))
        resource.setrlimit(resource.RLIMIT_AS, (mem_mb << 20, mem_mb << 20))
        os.nice(5)
    return apply


def run(cmd, cpu, mem_mb, cwd=None):
    """Runs cmd under the limits; returns (exit code, CPU seconds, wall, stderr)."""
    start = time.time()
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, cwd=cwd,
                                preexec_fn=limits(cpu, mem_mb))
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        text = err.read().decode("utf-8", "replace")
    return proc.returncode, usage.ru_utime + usage.ru_stime, time.time() - start, text


def check(domain, problem, plan_path):
    if not os.path.exists(plan_path):
        return False, "no plan file", None, None
    with open(domain) as d, open(problem) as p, open(plan_path) as pl:
        return validate.validate(d.read(), p.read(), pl.read())


def run_btforge(args, domain, problem, work):
    plan_path = os.path.join(work, "btforge.plan")
    if os.path.exists(plan_path):
        os.remove(plan_path)
    cmd = [args.btforge, "plan", "--format", "plan", "-o", plan_path,
           "--max-seconds", str(args.cpu)] + args.extra + [domain, problem]
    code, cpu, wall, err = run(cmd, args.cpu, args.mem_mb)
    row = {"bt_code": code, "bt_cpu": round(cpu, 3), "bt_wall": round(wall, 3)}
    if code == 0:
        ok, msg, length, cost = check(domain, problem, plan_path)
        row.update(bt_valid=ok, bt_msg=msg, bt_len=length, bt_cost=cost)
    else:
        last = [l for l in err.strip().splitlines() if l.strip()]
        row.update(bt_valid=None, bt_msg=(last[-1] if last else "exit %d" % code)[:160])
    return row


def run_fd(args, domain, problem, work):
    fd_work = os.path.join(work, "fd")
    shutil.rmtree(fd_work, ignore_errors=True)
    os.makedirs(fd_work)
    cmd = [sys.executable, os.path.join(args.fd, "fast-downward.py"), "--alias", "lama-first",
           os.path.abspath(domain), os.path.abspath(problem)]
    code, cpu, wall, err = run(cmd, args.cpu, args.mem_mb, cwd=fd_work)
    plan_path = os.path.join(fd_work, "sas_plan")
    row = {"fd_code": code, "fd_cpu": round(cpu, 3)}
    if os.path.exists(plan_path):
        ok, msg, length, cost = check(domain, problem, plan_path)
        row.update(fd_valid=ok, fd_msg=msg, fd_len=length, fd_cost=cost)
    else:
        row.update(fd_valid=None, fd_msg="exit %d" % code)
    return row


def parse_cell(text):
    if text in ("", None):
        return None
    if text in ("True", "False"):
        return text == "True"
    try:
        number = float(text)
    except ValueError:
        return text
    return int(number) if number.is_integer() and "." not in text else number


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def fmt(value, digits=2):
    if value is None:
        return "-"
    if isinstance(value, float):
        return ("%." + str(digits) + "f") % value
    return str(value)


def table(rows, with_fd):
    domains = []
    for r in rows:
        if r["domain"] not in domains:
            domains.append(r["domain"])
    head = "| domain | n | solved | valid | median CPU s | median length | median cost |"
    sep = "|---|---:|---:|---:|---:|---:|---:|"
    if with_fd:
        head += " FD solved | FD valid | FD median CPU s | length / FD | cost / FD |"
        sep += "---:|---:|---:|---:|---:|"
    lines = [head, sep]

    def line(name, rs):
        solved = [r for r in rs if r["bt_code"] == 0]
        valid = [r for r in solved if r.get("bt_valid")]
        cells = [name, len(rs), len(solved), len(valid),
                 fmt(median([r["bt_cpu"] for r in solved])),
                 fmt(median([r["bt_len"] for r in valid]), 0),
                 fmt(median([r["bt_cost"] for r in valid]), 0)]
        if with_fd:
            fds = [r for r in rs if r.get("fd_cost") is not None]
            fdv = [r for r in fds if r.get("fd_valid")]
            both = [r for r in rs if r.get("bt_valid") and r.get("fd_valid")]
            ratio = lambda k: median([r["bt_" + k] / r["fd_" + k] for r in both
                                      if r["fd_" + k]])
            cells += [len(fds), len(fdv), fmt(median([r["fd_cpu"] for r in fds])),
                      fmt(ratio("len")), fmt(ratio("cost"))]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")

    for d in domains:
        line(d, [r for r in rows if r["domain"] == d])
    line("**all**", rows)
    return "\n".join(lines)


def instances(args):
    if args.suite == "strips230":
        chosen = STRIPS230
    elif args.suite == "costs":
        chosen = [(d, args.per_domain) for d in COSTS]
    elif args.suite == "first":
        chosen = [(d, 1) for d in sorted(os.listdir(args.root))
                  if os.path.isdir(os.path.join(args.root, d)) and not d.startswith(".")
                  and d != "unofficial-reformulations"]
    else:
        chosen = [(d, args.per_domain) for d in args.domains.split(",")]
    for folder, count in chosen:
        path = os.path.join(args.root, folder)
        probs = problems(path)
        for prob in probs[:count] if count else probs:
            yield folder, os.path.join(path, prob)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--btforge")
    ap.add_argument("--root", default="/work/ipc", help="the extracted benchmarks")
    ap.add_argument("--suite", choices=["strips230", "costs", "first", "domains"],
                    default="domains")
    ap.add_argument("--domains", default="", help="comma-separated folders (--suite domains)")
    ap.add_argument("--per-domain", type=int, default=10, help="first N problems; 0 = all")
    ap.add_argument("--cpu", type=int, default=30, help="CPU seconds per run")
    ap.add_argument("--mem-mb", type=int, default=6144, help="address space per run")
    ap.add_argument("--fd", help="a Fast Downward checkout to run LAMA-first from")
    ap.add_argument("--csv", help="write one row per instance here")
    ap.add_argument("--extra", action="append", default=[],
                    help="an extra argument for btforge plan (repeatable)")
    ap.add_argument("--table", nargs="+", metavar="CSV",
                    help="only print the table of earlier runs' CSV files (a later file's row "
                         "replaces an earlier one of the same instance)")
    args = ap.parse_args()
    if args.table:
        merged = {}
        for path in args.table:
            with open(path) as f:
                for r in csv.DictReader(f):
                    merged[(r["domain"], r["problem"])] = {k: parse_cell(v) for k, v in r.items()}
        rows = list(merged.values())
        print(table(rows, any("fd_cpu" in r and r["fd_cpu"] is not None for r in rows)))
        return 0
    if not args.btforge:
        ap.error("--btforge is required")
    if args.suite == "domains" and not args.domains:
        ap.error("--domains is required with --suite domains")

    rows = []
    with tempfile.TemporaryDirectory(prefix="ipc_") as work:
        for folder, problem in instances(args):
            domain = domain_for(os.path.dirname(problem), os.path.basename(problem))
            row = {"domain": folder, "problem": os.path.basename(problem)}
            if domain is None:
                row.update(bt_code=-1, bt_cpu=0, bt_msg="no domain file")
            else:
                row.update(run_btforge(args, domain, problem, work))
                if args.fd:
                    row.update(run_fd(args, domain, problem, work))
            rows.append(row)
            print("%-28s %-28s bt %s cpu %.2f len %s cost %s %s%s" % (
                folder, row["problem"], row["bt_code"], row["bt_cpu"], row.get("bt_len"),
                row.get("bt_cost"), "" if row.get("bt_valid") else row.get("bt_msg", ""),
                "  | fd cpu %.2f len %s cost %s %s" % (
                    row["fd_cpu"], row.get("fd_len"), row.get("fd_cost"),
                    "" if row.get("fd_valid") else row.get("fd_msg", ""))
                if "fd_cpu" in row else ""), file=sys.stderr, flush=True)
    if args.csv:
        keys = []
        for r in rows:
            keys += [k for k in r if k not in keys]
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)
    print(table(rows, bool(args.fd)))
    invalid = [r for r in rows if r.get("bt_valid") is False]
    return 1 if invalid else 0


if __name__ == "__main__":
    sys.exit(main())
