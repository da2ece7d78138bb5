#!/usr/bin/python3
"""Smooths every formation scenario under both dynamics models, side by side in one run.

For each scenario file it runs formation-plan with the file's own settings twice, alternating: with
`dynamics: zoh` (the default: inputs held over each step, seed Eq. 2.18) and with `dynamics: euler` (the
seed's Eqs. 2.19-2.25), from the same planner seed, and prints a Markdown table of the smoothing time,
the cost, the certified and the sampled minimum margins and the status of each. With --baseline-app it
also runs an older formation-plan on the unchanged file (a build of an earlier commit), in the same
alternation, for the speed comparison.

    scripts/compare_dynamics.py --app build/apps/formation-plan [--baseline-app OLD] [--out DIR] [SCENARIO.yaml ...]
"""
import argparse
import glob
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def with_dynamics(scenario, model, directory):
    """A copy of the scenario file with its dynamics key set to model."""
    with open(scenario) as f:
        lines = [line for line in f.read().splitlines() if not line.startswith("dynamics:")]
    path = os.path.join(directory, os.path.basename(scenario))
    with open(path, "w") as f:
        f.write("\n".join(lines + ["dynamics: " + model]) + "\n")
    return path


def run(app, scenario, out, options=()):
    """formation-plan on scenario (with the extra command-line options) into out; its summary.json, or None.
    The summary gets "process_cpu_s": the run's user + system CPU time (the load inflates it far less than
    the wall clock)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([app, scenario, *options, "--out", out, "--quiet"], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        return None
    summary["process_cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return summary


def cell(summary, key, digits=4):
    value = None if summary is None else summary.get(key)
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--app", required=True, help="the formation-plan program")
    parser.add_argument("--baseline-app", default=None, help="an older formation-plan, run on the unchanged file")
    parser.add_argument("--out", default=None, help="where the runs' result directories go (default: a temp dir)")
    parser.add_argument("scenarios", nargs="*", help="scenario files (default: every formation file)")
    args = parser.parse_args()
    scenarios = args.scenarios or sorted(
        s for s in glob.glob(os.path.join(SOURCE, "scenarios", "*.yaml")) if "kind: plane" not in open(s).read())
    root = args.out or tempfile.mkdtemp(prefix="compare_dynamics_")
    print(f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; "
          f"load {os.getloadavg()[0]:.2f}; command: {' '.join(sys.argv)}\n")
    baseline = " | baseline time s | baseline cost | baseline sampled margin" if args.baseline_app else ""
    print("| scenario | N | zoh time s | zoh cost | zoh certified margin | zoh sampled margin | zoh feasible "
          "| euler time s | euler cost | euler certified margin | euler feasible" + baseline + " |")
    print("|---|---|---|---|---|---|---|---|---|---|---|" + ("---|---|---|" if args.baseline_app else ""))
    for scenario in scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        row = {}
        for model in ("zoh", "euler"):
            directory = os.path.join(root, model)
            os.makedirs(directory, exist_ok=True)
            copy = with_dynamics(scenario, model, directory)
            row[model] = run(args.app, copy, os.path.join(directory, name))
        if args.baseline_app:
            os.makedirs(os.path.join(root, "baseline"), exist_ok=True)
            row["baseline"] = run(args.baseline_app, scenario, os.path.join(root, "baseline", name))
        zoh, euler = row["zoh"], row["euler"]
        count = cell(zoh, "num_spacecraft")
        print(f"| {name} | {count} | {cell(zoh, 'smoothing_time_s', 3)} | {cell(zoh, 'cost_after', 5)} "
              f"| {cell(zoh, 'min_margin_certified', 3)} | {cell(zoh, 'min_margin_fine', 3)} "
              f"| {cell(zoh, 'trajectory_feasible')} | {cell(euler, 'smoothing_time_s', 3)} "
              f"| {cell(euler, 'cost_after', 5)} | {cell(euler, 'min_margin_certified', 3)} "
              f"| {cell(euler, 'trajectory_feasible')}"
              + (f" | {cell(row['baseline'], 'smoothing_time_s', 3)} | {cell(row['baseline'], 'cost_after', 5)} "
                 f"| {cell(row['baseline'], 'min_margin_fine', 3)}" if args.baseline_app else "")
              + " |", flush=True)


if __name__ == "__main__":
    main()
