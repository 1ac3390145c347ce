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

--fd-from CSV [CSV ...] takes Fast Downward's columns (fd_*) of an instance from
earlier runs' CSV files instead of running it again (a later file's row
replaces an earlier one's); with --bt-if-fd-under, btforge then runs only where
that earlier plan was valid and under the bound. An instance those files do not
hold gets a fresh FD run with --fd DIR, else it is left out under
--bt-if-fd-under (and runs btforge alone otherwise):

    run_ipc.py --btforge B --suite strips --per-domain 0 --cpu 10
        --bt-if-fd-under 1 --fd-from s230.csv fast_rest.csv --csv again.csv --fast-check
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


def run(cmd, cpu, mem_mb, cwd=None, stdout_path=None):
    """Runs cmd under the limits; returns (exit code, CPU seconds, wall, stderr)."""
    start = time.time()
    out = open(stdout_path, "wb") if stdout_path else subprocess.DEVNULL
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, cwd=cwd,
                                preexec_fn=limits(cpu, mem_mb))
        _, status, usage = os.wait4(proc.pid, 0)
        if stdout_path:
            out.close()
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
    log_path = os.path.join(fd_work, "fd.log")
    code, cpu, wall, err = run(cmd, args.fd_cpu or args.cpu, args.mem_mb, cwd=fd_work,
                               stdout_path=log_path)
    plan_path = os.path.join(fd_work, "sas_plan")
    row = {"fd_code": code, "fd_cpu": round(cpu, 3)}
    # The search component's own clock (translator excluded) and the translator's CPU,
    # from Fast Downward's log, beside the whole process's CPU.
    with open(log_path, errors="replace") as f:
        log = f.read()
    found = re.findall(r"^(?:\[t=[^]]*\] )?Total time: ([0-9.]+)s", log, re.M)
    row["fd_search"] = float(found[-1]) if found else None
    found = re.findall(r"^Done! \[([0-9.]+)s CPU", log, re.M)
    row["fd_translate"] = float(found[-1]) if found else None
    if os.path.exists(plan_path):
        ok, msg, length, cost = check(domain, problem, plan_path)
        row.update(fd_valid=ok, fd_msg=msg, fd_len=length, fd_cost=cost)
    else:
        row.update(fd_valid=None, fd_msg="exit %d" % code)
    return row


def fd_columns(args, folder, domain, problem, work):
    """Fast Downward's columns for one instance: the --fd-from files' row if they hold
    it, else a fresh run with --fd, else None."""
    if args.fd_from and not hasattr(args, "fd_earlier"):
        args.fd_earlier = {}
        for path in args.fd_from:
            with open(path) as f:
                for r in csv.DictReader(f):
                    if r.get("fd_cpu") not in (None, ""):
                        args.fd_earlier[(r["domain"], r["problem"])] = {
                            k: parse_cell(v) for k, v in r.items() if k.startswith("fd_")}
    earlier = getattr(args, "fd_earlier", {}).get((folder, os.path.basename(problem)))
    if earlier is not None:
        return dict(earlier)
    return run_fd(args, domain, problem, work) if args.fd else None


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


def domains_in_order(rows):
    """The rows' domains, each once, in the order they first appear."""
    return list(dict.fromkeys(r["domain"] for r in rows))


def table(rows, with_fd):
    domains = domains_in_order(rows)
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


def ratio_table(rows, flag=1.3, cost_flag=1.1):
    """Per domain, over the instances both planners solve with a valid plan: CPU (whole
    process) and plan length and cost of btforge over Fast Downward's, and the instances
    whose length ratio is over `flag` and those whose cost ratio is over `cost_flag`."""
    domains = domains_in_order(rows)
    lines = ["| domain | both valid | median CPU bt / FD | median of CPU ratios | "
             "length / FD median | max | cost / FD median | max | length ratio > %.1f | "
             "cost ratio > %.1f |" % (flag, cost_flag),
             "|---|---:|---:|---:|---:|---:|---:|---:|---|---|"]

    def ratios(both, key):
        return [r["bt_" + key] / r["fd_" + key] for r in both if r.get("fd_" + key)]

    def line(name, rs, list_flagged):
        both = [r for r in rs if r.get("bt_valid") and r.get("fd_valid")]
        bt_cpu = median([r["bt_cpu"] for r in both])
        fd_cpu = median([r["fd_cpu"] for r in both])
        cpu = [r["bt_cpu"] / r["fd_cpu"] for r in both if r.get("fd_cpu")]
        length, cost = ratios(both, "len"), ratios(both, "cost")
        def listed(key, limit):
            over = [r for r in both if r.get("fd_" + key) and r["bt_" + key] / r["fd_" + key] > limit]
            if not list_flagged:
                return str(len(over))
            return ", ".join("%s %d/%d" % (re.sub(r"\.pddl$", "", r["problem"]), r["bt_" + key],
                                           r["fd_" + key]) for r in over)
        cells = [name, len(both),
                 fmt(bt_cpu / fd_cpu if bt_cpu is not None and fd_cpu else None),
                 fmt(median(cpu)), fmt(median(length)), fmt(max(length) if length else None),
                 fmt(median(cost)), fmt(max(cost) if cost else None),
                 listed("len", flag) or "-", listed("cost", cost_flag) or "-"]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")

    for d in domains:
        line(d, [r for r in rows if r["domain"] == d], True)
    line("**all**", rows, False)
    return "\n".join(lines)


def fd_fast(r, under):
    """Fast Downward found a valid plan in under `under` s: whole process, or its search
    component's own clock (translator excluded)."""
    return bool(r.get("fd_valid")) and (
        (r.get("fd_cpu") is not None and r["fd_cpu"] < under) or
        (r.get("fd_search") is not None and r["fd_search"] < under))


def fast_check(rows, under=1.0, within=10.0):
    """The instances Fast Downward solves in under `under` s that btforge does not solve
    with a valid plan within `within` s CPU, and a per-domain count."""
    domains = domains_in_order(rows)
    out = ["| domain | instances | FD valid | FD under %g s (whole process) | FD under %g s "
           "(whole process or search component) | of those, btforge valid within %g s | misses |"
           % (under, under, within), "|---|---:|---:|---:|---:|---:|---|"]
    misses = []

    def ok(r):
        return r.get("bt_code") == 0 and r.get("bt_valid") and r["bt_cpu"] <= within

    for d in domains + [None]:
        rs = [r for r in rows if d is None or r["domain"] == d]
        fast = [r for r in rs if fd_fast(r, under)]
        bad = [r for r in fast if not ok(r)]
        if d is not None:
            misses += bad
        out.append("| %s | %d | %d | %d | %d | %d | %s |" % (
            d or "**all**", len(rs), len([r for r in rs if r.get("fd_valid")]),
            len([r for r in fast if r["fd_cpu"] < under]), len(fast), len(fast) - len(bad),
            ", ".join(re.sub(r"\.pddl$", "", r["problem"]) for r in bad)
            if d is not None else str(len(bad))))
    out += ["", "| domain | problem | FD CPU s (whole / search) | FD length | btforge exit | "
            "btforge CPU s | btforge length | btforge message |", "|---|---|---:|---:|---:|---:|---:|---|"]
    for r in misses:
        out.append("| %s | %s | %s / %s | %s | %s | %s | %s | %s |" % (
            r["domain"], r["problem"], fmt(r.get("fd_cpu")), fmt(r.get("fd_search")),
            fmt(r.get("fd_len")), fmt(r.get("bt_code")), fmt(r.get("bt_cpu")),
            fmt(r.get("bt_len")), (r.get("bt_msg") or "").replace("|", "/")))
    return "\n".join(out)


def strips_folders(root):
    """Folders whose domain files use no feature beyond STRIPS, typing, negative and
    equality preconditions: no action costs, ADL, conditional effects, derived predicates,
    numbers or durations (the requirements and the constructs both looked at)."""
    bad = re.compile(r"(:action-costs|:adl|:conditional-effects|:derived|:fluents|"
                     r":numeric-fluents|:durative|:quantified|:disjunctive|:universal|"
                     r":existential|\(\s*(forall|exists|when|increase|imply|or)\b)", re.I)
    chosen = []
    for d in sorted(os.listdir(root)):
        path = os.path.join(root, d)
        if not os.path.isdir(path) or d.startswith(".") or d == "unofficial-reformulations":
            continue
        domains = [f for f in os.listdir(path) if "domain" in f and f.endswith(".pddl")]
        if not domains:
            continue
        texts = []
        for f in domains:
            with open(os.path.join(path, f)) as fh:
                texts.append(re.sub(r";[^\n]*", "", fh.read()))
        if not any(bad.search(t) for t in texts):
            chosen.append(d)
    return chosen


def folders(args):
    """The suite's (folder, first N problems; 0 = all), in the order they run."""
    if args.suite == "strips230":
        chosen = STRIPS230
    elif args.suite == "costs":
        chosen = [(d, args.per_domain) for d in COSTS]
    elif args.suite == "strips":
        chosen = [(d, args.per_domain) for d in strips_folders(args.root)]
        if args.domains:
            # --domains orders (and restricts to) the STRIPS folders it names first.
            named = args.domains.split(",")
            chosen = [(d, c) for d in named for (e, c) in chosen if e == d] + \
                ([] if args.only_named else [(d, c) for (d, c) in chosen if d not in named])
    elif args.suite == "first":
        chosen = [(d, 1) for d in sorted(os.listdir(args.root))
                  if os.path.isdir(os.path.join(args.root, d)) and not d.startswith(".")
                  and d != "unofficial-reformulations"]
    else:
        chosen = [(d, args.per_domain) for d in args.domains.split(",")]
    return chosen


def instances(args):
    skip = set()
    for path in args.skip:
        with open(path) as f:
            skip |= {(r["domain"], r["problem"]) for r in csv.DictReader(f)}
    for folder, count in folders(args):
        path = os.path.join(args.root, folder)
        probs = problems(path)
        for prob in probs[:count] if count else probs:
            if (folder, prob) not in skip:
                yield folder, os.path.join(path, prob)


def write_csv(path, rows):
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--btforge")
    ap.add_argument("--root", default="/work/ipc", help="the extracted benchmarks")
    ap.add_argument("--suite", choices=["strips230", "costs", "first", "domains", "strips"],
                    default="domains",
                    help="strips: every folder whose domain is plain STRIPS (no costs, no ADL); "
                         "with --domains, those named run first")
    ap.add_argument("--only-named", action="store_true",
                    help="--suite strips: only the folders --domains names")
    ap.add_argument("--list", action="store_true", help="print the suite's folders and stop")
    ap.add_argument("--fd-cpu", type=int, help="CPU seconds per Fast Downward run (--cpu)")
    ap.add_argument("--bt-if-fd-under", type=float, metavar="S",
                    help="run Fast Downward first and btforge only where FD's plan is valid "
                         "and took under S s (whole process or search component)")
    ap.add_argument("--fd-from", nargs="+", default=[], metavar="CSV",
                    help="take Fast Downward's columns from these earlier runs' CSV files "
                         "instead of running it (a fresh run with --fd where they lack the "
                         "instance)")
    ap.add_argument("--skip", nargs="+", default=[], metavar="CSV",
                    help="skip the instances these earlier runs' CSV files hold")
    ap.add_argument("--fast-check", nargs="*", type=float, metavar=("UNDER", "WITHIN"),
                    help="also print the instances FD solves in under UNDER s (1) that btforge "
                         "does not solve within WITHIN s CPU (10)")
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
        with_fd = any("fd_cpu" in r and r["fd_cpu"] is not None for r in rows)
        print(table(rows, with_fd))
        if with_fd:
            print()
            print(ratio_table(rows))
        if args.fast_check is not None:
            print()
            print(fast_check(rows, *args.fast_check))
        return 0
    if args.list:
        for folder, count in folders(args):
            total = len(problems(os.path.join(args.root, folder)))
            print(folder, min(count, total) if count else total)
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
            elif args.bt_if_fd_under is not None:
                fd = fd_columns(args, folder, domain, problem, work)
                if fd is None:
                    continue  # no FD row to decide by: left out
                row.update(fd)
                if fd_fast(row, args.bt_if_fd_under):
                    row.update(run_btforge(args, domain, problem, work))
                else:
                    row.update(bt_code=-2, bt_cpu=0,
                               bt_msg="not run: FD not under %g s" % args.bt_if_fd_under)
            else:
                row.update(run_btforge(args, domain, problem, work))
                row.update(fd_columns(args, folder, domain, problem, work) or {})
            rows.append(row)
            if args.csv:
                write_csv(args.csv, rows)  # after every instance: a stopped run keeps its rows
            print("%-28s %-28s bt %s cpu %.2f len %s cost %s %s%s" % (
                folder, row["problem"], row["bt_code"], row["bt_cpu"], row.get("bt_len"),
                row.get("bt_cost"), "" if row.get("bt_valid") else row.get("bt_msg", ""),
                "  | fd cpu %.2f len %s cost %s %s" % (
                    row["fd_cpu"], row.get("fd_len"), row.get("fd_cost"),
                    "" if row.get("fd_valid") else row.get("fd_msg", ""))
                if "fd_cpu" in row else ""), file=sys.stderr, flush=True)
    if args.csv:
        write_csv(args.csv, rows)
    with_fd = any("fd_cpu" in r for r in rows)
    print(table(rows, with_fd))
    if with_fd:
        print()
        print(ratio_table(rows))
    if args.fast_check is not None:
        print()
        print(fast_check(rows, *args.fast_check))
    invalid = [r for r in rows if r.get("bt_valid") is False]
    return 1 if invalid else 0


if __name__ == "__main__":
    sys.exit(main())
