#!/usr/bin/python3
"""Smoothing time against the number of spacecraft (issue 15): formation-plan on the swarm_N family
(scenarios/generate_large.py --swarm N, the antipodal sphere swap of seed 3.4.7's spirit) with each
smoother, side by side in one run, from the same planner seed.

    scripts/smoothing_scaling.py --app PREFIX/bin/formation-plan [--sizes 4,8,16,32,64,128,256]
        [--smoothers scp,ipopt] [--max ipopt=32] [--work DIR] [--figure PNG]

Per size every smoother runs once, alternating, so that both see the same load. --max SMOOTHER=N
skips that smoother above N spacecraft (Ipopt's joint KKT factorization costs about K (19 N)^3; past
32 spacecraft it only measures its time limit). Writes DIR/smoothing_scaling.csv, the log-log figure
(hollow markers: the run ended at its time limit, so the point is a lower bound on the time to
converge) and prints a Markdown table with the fitted exponent of every smoother over its converged
sizes from --fit-from on.
"""
import argparse
import math
import csv
import os
import platform
import subprocess
import sys

from compare_dynamics import SOURCE, run
from scaling_benchmark import fit, save_loglog


def scenario_file(n, work):
    shipped = os.path.join(SOURCE, "scenarios", "swarm", "swarm_%d.yaml" % n)
    if os.path.exists(shipped):
        return shipped
    subprocess.run([sys.executable, os.path.join(SOURCE, "scenarios", "generate_large.py"), "--swarm", str(n), work],
                   check=True, stdout=subprocess.DEVNULL)
    return os.path.join(work, "swarm_%d.yaml" % n)


def measure(args, sizes, smoothers, limits):
    rows = []
    for n in sizes:
        scenario = scenario_file(n, args.work)
        for smoother in smoothers:
            if n > limits.get(smoother, n):
                continue
            summary = run(args.app, scenario, os.path.join(args.work, "%s_%d" % (smoother, n)),
                          ["--smoother", smoother])
            row = {"spacecraft": n, "smoother": smoother, "load": "%.2f" % os.getloadavg()[0]}
            for key in ("planning_time_s", "smoothing_time_s", "smoothing_iterations", "cost_before",
                        "cost_after", "cost_lower_bound", "min_margin_certified", "smoother_outcome",
                        "trajectory_feasible"):
                row[key] = None if summary is None else summary.get(key)
            rows.append(row)
            print("N %d %s: %s" % (n, smoother, row), file=sys.stderr, flush=True)
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def converged(row):
    return row["smoother_outcome"] == "converged" and row["trajectory_feasible"] is True


def report(rows, smoothers, args):
    print("| spacecraft | smoother | planning s | smoothing s | iterations | cost before | cost after "
          "| lower bound | certified margin | outcome | feasible | load |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        cells = [r[k] for k in ("spacecraft", "smoother", "planning_time_s", "smoothing_time_s",
                                "smoothing_iterations", "cost_before", "cost_after", "cost_lower_bound",
                                "min_margin_certified", "smoother_outcome", "trajectory_feasible", "load")]
        print("| " + " | ".join("-" if c is None else ("%.4g" % c if isinstance(c, float) else str(c))
                                for c in cells) + " |")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for smoother in smoothers:
        mine = [r for r in rows if r["smoother"] == smoother and r["smoothing_time_s"] is not None]
        done = [r for r in mine if converged(r)]
        stopped = [r for r in mine if not converged(r)]
        line, = ax.loglog([r["spacecraft"] for r in mine], [r["smoothing_time_s"] for r in mine], "-", alpha=0.5)
        ax.loglog([r["spacecraft"] for r in done], [r["smoothing_time_s"] for r in done], "o",
                  color=line.get_color(), label="%s, converged" % smoother)
        if stopped:
            ax.loglog([r["spacecraft"] for r in stopped], [r["smoothing_time_s"] for r in stopped], "o",
                      mfc="none", color=line.get_color(), label="%s, time limit or not converged" % smoother)
        fitted = [(r["spacecraft"], r["smoothing_time_s"]) for r in done if r["spacecraft"] >= args.fit_from]
        if len(fitted) >= 2:
            slope, intercept = fit(fitted)
            print("\n%s: fitted exponent over N = %s (converged): %.2f"
                  % (smoother, ", ".join(str(n) for n, _ in fitted), slope))
            ax.loglog([fitted[0][0], fitted[-1][0]], [math.exp(intercept) * n ** slope
                                                     for n in (fitted[0][0], fitted[-1][0])],
                      "--", color=line.get_color(), label="%s fit: t ~ N^%.2f" % (smoother, slope))
    save_loglog(fig, ax, "spacecraft N (swarm_N)", "smoothing time (s)", "Smoothing time against N", args.figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--app", required=True, help="the formation-plan program")
    parser.add_argument("--sizes", default="4,8,16,32,64,128,256")
    parser.add_argument("--smoothers", default="scp,ipopt")
    parser.add_argument("--max", action="append", default=["ipopt=32"], help="SMOOTHER=N: skip it above N")
    parser.add_argument("--fit-from", type=int, default=8, help="smallest N in the fitted exponents")
    parser.add_argument("--work", default="smoothing_scaling_runs")
    parser.add_argument("--figure", default=os.path.join(SOURCE, "docs", "figures", "smoothing_scaling.png"))
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    smoothers = args.smoothers.split(",")
    limits = {k: int(v) for k, v in (m.split("=") for m in args.max)}
    os.makedirs(args.work, exist_ok=True)
    print(f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; "
          f"load {os.getloadavg()[0]:.2f} at the start; command: {' '.join(sys.argv)}\n")
    rows = measure(args, sizes, smoothers, limits)
    write_csv(rows, os.path.join(args.work, "smoothing_scaling.csv"))
    report(rows, smoothers, args)


if __name__ == "__main__":
    main()
