#!/usr/bin/python3
"""Smooths every formation scenario with several smoothers, side by side in one run.

For each scenario file it runs formation-plan with the file's own settings once per variant, in
alternation and from the same planner seed, and prints a Markdown table of the smoothing time, the
cost, the certified minimum margin, the outcome and whether the trajectory was called feasible, and the
median CPU time of the whole process (planning included: a variant none gives that part alone). A
variant is SMOOTHER or SMOOTHER:DYNAMICS (the file's dynamics key replaced), e.g. scp, ipopt and
ipopt:euler (the smoother as it was before the zoh model, issue 14's speed reference). A variant
written base/SMOOTHER[:DYNAMICS] runs --baseline-app instead of --app (an older formation-plan, to
compare a change with the program before it in the same run).

    scripts/compare_smoothers.py --app build/apps/formation-plan [--variants scp,ipopt,ipopt:euler]
        [--baseline-app PREFIX/bin/formation-plan] [--repeat N] [--out DIR] [SCENARIO.yaml ...]
"""
import argparse
import glob
import os
import platform
import statistics
import sys
import tempfile

from compare_dynamics import SOURCE, cell, run, with_dynamics


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--app", required=True, help="the formation-plan program")
    parser.add_argument("--variants", default="scp,ipopt,ipopt:euler",
                        help="comma-separated [base/]SMOOTHER[:DYNAMICS]")
    parser.add_argument("--baseline-app", default=None, help="the formation-plan of the base/ variants")
    parser.add_argument("--repeat", type=int, default=1, help="runs per variant (the median time is shown)")
    parser.add_argument("--out", default=None, help="where the runs' result directories go (default: a temp dir)")
    parser.add_argument("scenarios", nargs="*", help="scenario files (default: every formation file)")
    args = parser.parse_args()
    variants = [v.split(":") for v in args.variants.split(",")]
    if any(v[0].startswith("base/") for v in variants) and args.baseline_app is None:
        parser.error("a base/ variant needs --baseline-app")
    scenarios = args.scenarios or sorted(
        s for s in glob.glob(os.path.join(SOURCE, "scenarios", "*.yaml")) if "kind: plane" not in open(s).read())
    root = args.out or tempfile.mkdtemp(prefix="compare_smoothers_")
    print(f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; "
          f"load {os.getloadavg()[0]:.2f} at the start; command: {' '.join(sys.argv)}\n")
    header = "| scenario | N |"
    for v in variants:
        name = ":".join(v)
        header += (f" {name} time s | {name} process CPU s | {name} cost | {name} certified margin "
                   f"| {name} outcome | {name} feasible |")
    print(header)
    print("|---|---|" + "---|---|---|---|---|---|" * len(variants))
    for scenario in scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        results = {":".join(v): [] for v in variants}
        for attempt in range(args.repeat):
            for v in variants:
                label = ":".join(v)
                directory = os.path.join(root, label.replace(":", "_").replace("/", "_"))
                os.makedirs(directory, exist_ok=True)
                source = with_dynamics(scenario, v[1], directory) if len(v) > 1 else scenario
                base = v[0].startswith("base/")
                results[label].append(run(args.baseline_app if base else args.app, source,
                                          os.path.join(directory, f"{name}_{attempt}"),
                                          ["--smoother", v[0][len("base/"):] if base else v[0]]))
        row = f"| {name} |"
        count = None
        for v in variants:
            runs = [r for r in results[":".join(v)] if r is not None]
            last = runs[-1] if runs else None
            count = count or cell(last, "num_spacecraft")
            times = [r["smoothing_time_s"] for r in runs if r.get("smoothing_time_s") is not None]
            time = f"{statistics.median(times):.3g}" if times else "-"
            cpu = f"{statistics.median(r['process_cpu_s'] for r in runs):.3g}" if runs else "-"
            row += (f" {time} | {cpu} | {cell(last, 'cost_after', 5)} | {cell(last, 'min_margin_certified', 3)} "
                    f"| {cell(last, 'smoother_outcome')} | {cell(last, 'trajectory_feasible')} |")
        print(row.replace(f"| {name} |", f"| {name} | {count} |", 1), flush=True)


if __name__ == "__main__":
    main()
