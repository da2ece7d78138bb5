#!/usr/bin/env python3
"""Planning at swarm scale (issue 19): the potential connector's planning time against N, and the
small problems before and after, both through formation-benchmark (OMPL's harness: a run's time is
the planner's solve(), its path checked by the certified motion validator: "correct solution").

  scripts/scaling_benchmark.py scaling [--sizes 4,8,...,1000] [--runs 5] [--work DIR]
      swarm_N files (scenarios/generate_large.py --swarm N; swarm_128 and swarm_256 are in
      scenarios/swarm/, the others are written into the work directory), RUNS seeds each; writes
      DIR/scaling.csv, docs/figures/scaling.png (log-log, with the fitted exponent) and prints a
      Markdown table for docs/results.md (with each campaign's process CPU time per run, which the
      shared machine's load does not inflate as it does the wall-clock times).
  scripts/scaling_benchmark.py compare --old OLD_BINARY [--runs 5] [--rounds 1] [--problems A,B] [--work DIR]
      the Table 3.1/3.2 problems and crossing/star_rotation 32 and 64, potential connector, RUNS
      seeds, the old binary and this build's alternately per problem, ROUNDS times (one run, the
      same load; medians over every round's runs, iterations compared seed by seed);
      prints median times, their ratio and whether the iteration counts of every seed are equal.
  scripts/scaling_benchmark.py plot [--work DIR]
      the table, exponent and figure again from DIR/scaling.csv.

Only the Python standard library and Debian's python3-matplotlib (for the figure).
"""
import argparse
import csv
import math
import os
import resource
import statistics
import subprocess
import sys

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NEW_BINARY = os.path.join(SOURCE, "build", "apps", "formation-benchmark")
SMALL = ["three_spacecraft", "formation_rotation", "formation_reflection", "formation_shape_change",
         "crossing_8", "crossing_16", "star_rotation_8", "star_rotation_16", "diagonal_to_star_8",
         "diagonal_to_star_16", "crossing_32", "crossing_64", "star_rotation_32", "star_rotation_64"]


def load():
    return open("/proc/loadavg").read().split()[:3]


def run_campaign(binary, name, scenario, runs, time_limit, work):
    """Runs formation-benchmark on one scenario, potential connector; returns a list of run dicts."""
    os.makedirs(work, exist_ok=True)
    cfg = os.path.join(work, name + ".cfg")
    log = name + ".log"  # benchmark.output is the directory of DIR/<problem name>.log
    with open(cfg, "w") as f:
        f.write("[problem]\nname = %s\nscenario = %s\n\n[benchmark]\ntime_limit = %g\nmem_limit = 8192\n"
                "run_count = %d\noutput = %s\nsave_paths = none\nseed = 1\n\n[planner]\n"
                "potential = connectorrrt\npotential.connector = potential\n"
                % (name, os.path.abspath(scenario), time_limit, runs, os.path.abspath(work)))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, cfg, "--out", work, "-q"], check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    runs_out = parse_log(os.path.join(work, log))
    # The process's CPU time per run (set-up, OMPL's property sampling, solve, path checks): unlike
    # the harness's wall-clock time it does not grow with the other engineers' load.
    cpu = (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime) / max(1, len(runs_out))
    for r in runs_out:
        r["cpu"] = cpu
    return runs_out


def parse_log(path):
    lines = [l.rstrip("\n") for l in open(path)]
    i = next(k for k, l in enumerate(lines) if l.endswith("properties for each run"))
    count = int(lines[i].split()[0])
    names = [" ".join(l.split()[:-1]) for l in lines[i + 1:i + 1 + count]]
    runs = int(lines[i + 1 + count].split()[0])
    out = []
    for l in lines[i + 2 + count:i + 2 + count + runs]:
        values = [v.strip() for v in l.split(";")][:count]
        out.append(dict(zip(names, values)))
    return out


def summary(runs):
    times = [float(r["time"]) for r in runs]
    solved = [r.get("solved") == "1" and r.get("correct solution") == "1" for r in runs]
    return {"median": statistics.median(times), "min": min(times), "max": max(times),
            "solved": sum(solved), "runs": len(runs),
            "iterations": [int(r["iterations"]) for r in runs],
            "seeds": [int(r["seed"]) for r in runs],
            "cpu": statistics.mean(r.get("cpu", float("nan")) for r in runs)}


def fit(points):
    """Least-squares slope and intercept of log t against log N."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return slope, my - slope * mx


def scaling(args):
    sizes = [int(s) for s in args.sizes.split(",")]
    os.makedirs(args.work, exist_ok=True)
    rows = []
    print("load before:", " ".join(load()), file=sys.stderr)
    for n in sizes:
        shipped = os.path.join(SOURCE, "scenarios", "swarm", "swarm_%d.yaml" % n)
        if os.path.exists(shipped):
            scenario = shipped
        else:
            subprocess.run([sys.executable, os.path.join(SOURCE, "scenarios", "generate_large.py"), "--swarm",
                            str(n), args.work], check=True, stdout=subprocess.DEVNULL)
            scenario = os.path.join(args.work, "swarm_%d.yaml" % n)
        s = summary(run_campaign(args.binary, "swarm_%d" % n, scenario, args.runs, args.time_limit, args.work))
        s["n"] = n
        s["constraints"] = n * (n - 1) // 2 + n
        rows.append(s)
        print("N %d: median %.3f s, %d/%d solved, iterations %s, load %s" % (
            n, s["median"], s["solved"], s["runs"], s["iterations"], " ".join(load())), file=sys.stderr)
    with open(os.path.join(args.work, "scaling.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["spacecraft", "constraints", "median_s", "min_s", "max_s", "solved", "runs", "iterations",
                    "cpu_per_run_s"])
        for r in rows:
            w.writerow([r["n"], r["constraints"], "%.4f" % r["median"], "%.4f" % r["min"], "%.4f" % r["max"],
                        r["solved"], r["runs"], " ".join(map(str, r["iterations"])), "%.3f" % r["cpu"]])
    print("load after:", " ".join(load()), file=sys.stderr)
    report(rows, args)


def read_csv(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append({"n": int(r["spacecraft"]), "constraints": int(r["constraints"]),
                         "median": float(r["median_s"]), "min": float(r["min_s"]), "max": float(r["max_s"]),
                         "solved": int(r["solved"]), "runs": int(r["runs"]),
                         "iterations": [int(v) for v in r["iterations"].split()],
                         "cpu": float(r.get("cpu_per_run_s") or "nan")})
    return rows


def report(rows, args):
    """The Markdown table, the fitted exponent (sizes from --fit-from whose every run solved) and the
    log-log figure (sizes with an unsolved run drawn hollow: their median is a time limit)."""
    fitted = [(r["n"], r["median"]) for r in rows if r["n"] >= args.fit_from and r["solved"] == r["runs"]]
    slope, intercept = fit(fitted) if len(fitted) >= 2 else (float("nan"), 0.0)
    print("| spacecraft | constraints | median (s) | min-max (s) | solved | iterations per seed | "
          "process CPU per run (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %d | %d | %.3f | %.3f-%.3f | %d/%d | %s | %.2f |" % (
            r["n"], r["constraints"], r["median"], r["min"], r["max"], r["solved"], r["runs"],
            " ".join(map(str, r["iterations"])), r["cpu"]))
    print("\nfitted exponent (every run solved, N >= %d: %s): %.2f"
          % (args.fit_from, ", ".join(str(n) for n, _ in fitted), slope))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    solved = [r for r in rows if r["solved"] == r["runs"]]
    unsolved = [r for r in rows if r["solved"] != r["runs"]]
    ax.loglog([r["n"] for r in solved], [r["median"] for r in solved], "o-",
              label="median of %d seeds, all solved" % rows[0]["runs"])
    if unsolved:
        ax.loglog([r["n"] for r in unsolved], [r["median"] for r in unsolved], "o", mfc="none",
                  label="not all solved (median at the time limit)")
    for r in rows:
        ax.plot([r["n"], r["n"]], [r["min"], r["max"]], "-", color="0.6")
    if len(fitted) >= 2:
        xs = [fitted[0][0], fitted[-1][0]]
        ax.loglog(xs, [math.exp(intercept) * x ** slope for x in xs], "--",
                  label="fit N = %d-%d: t ~ N^%.2f" % (xs[0], xs[1], slope))
    save_loglog(fig, ax, "spacecraft N (swarm_N, N(N-1)/2 + N constraints)", "planning time (s)",
                "Potential connector at swarm scale", args.figure)


def save_loglog(fig, ax, xlabel, ylabel, title, path):
    """Labels, grid and legend of a log-log figure; writes it to path."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    print("wrote", path, file=sys.stderr)


def compare(args):
    print("| problem | old median (s) | new median (s) | new/old | solved old/new | iterations equal |")
    print("| --- | --- | --- | --- | --- | --- |")
    print("load before:", " ".join(load()), file=sys.stderr)
    for name in (args.problems.split(",") if args.problems else SMALL):
        scenario = os.path.join(SOURCE, "scenarios", name + ".yaml")
        # ROUNDS alternations of the two binaries (RUNS seeds each), so that both see the same load.
        old_runs, new_runs = [], []
        for r in range(args.rounds):
            old_runs += run_campaign(args.old, "%s_old_%d" % (name, r), scenario, args.runs, 60, args.work)
            new_runs += run_campaign(args.binary, "%s_new_%d" % (name, r), scenario, args.runs, 60, args.work)
        old, new = summary(old_runs), summary(new_runs)
        print("| %s | %.4f | %.4f | %.2f | %d/%d | %s |" % (
            name, old["median"], new["median"], new["median"] / old["median"], old["solved"], new["solved"],
            "yes" if old["iterations"] == new["iterations"] else "no: %s / %s" % (old["iterations"],
                                                                             new["iterations"])))
        sys.stdout.flush()
    print("load after:", " ".join(load()), file=sys.stderr)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["scaling", "compare", "plot"])
    p.add_argument("--binary", default=NEW_BINARY, help="formation-benchmark to measure (default: this build's)")
    p.add_argument("--old", help="compare: the formation-benchmark of the baseline")
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--rounds", type=int, default=1, help="compare: alternations of old and new per problem")
    p.add_argument("--problems", help="compare: comma-separated scenario names (default: the 14 small ones)")
    p.add_argument("--sizes", default="4,8,16,32,64,128,256,512,1000")
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--fit-from", type=int, default=64, help="smallest N in the fitted exponent")
    p.add_argument("--work", default="scaling_runs")
    p.add_argument("--figure", default=os.path.join(SOURCE, "docs", "figures", "scaling.png"))
    args = p.parse_args()
    if args.what == "compare" and not args.old:
        p.error("compare needs --old")
    if args.what == "plot":
        report(read_csv(os.path.join(args.work, "scaling.csv")), args)
    else:
        (scaling if args.what == "scaling" else compare)(args)


if __name__ == "__main__":
    main()
