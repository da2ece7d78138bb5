#!/usr/bin/python3
"""Runs benchmark configs with formation-benchmark and coverage maps with coverage-map, turns the logs
into one Planner Arena database (Debian's ompl_benchmark_statistics), a Markdown summary per experiment
and planner, and (with --doc) the generated part of docs/results.md with its figures
(scripts/write_results.py).

    scripts/make_results.py --app build/apps/formation-benchmark --out results benchmarks/configs/*.cfg
    scripts/make_results.py ... --mpirun "mpirun -np 4"     # spread each campaign over 4 ranks
    scripts/make_results.py ... --coverage-app build/benchmarks/coverage-map --doc docs/results.md
    scripts/make_results.py --out results --no-run --doc docs/results.md   # only rebuild db, tables, doc

Logs go to OUT/logs/<config stem>/ (one per rank under MPI), coverage maps to OUT/coverage/, the
database to OUT/benchmarks.db, the summary to OUT/tables.md, and the machine, commit, date and command
of every campaign and map to OUT/provenance.json (merged, so that campaigns run at different times keep
their own). A config whose campaign fails or is interrupted stops the script; its finished runs stay in
the .partial log, which is not converted."""
import argparse
import datetime
import glob
import json
import os
import platform
import shlex
import shutil
import sqlite3
import subprocess
import sys
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The coverage maps of seed section 3.3.1 (Figs. 3.10-3.13: direct and potential), and the random
# connector with the 8 trials the seed found fastest, as a third map.
COVERAGE_SCENARIOS = ["obstacle_field_2d", "narrow_passage_2d"]
COVERAGE_CONNECTORS = [("direct", []), ("potential", []), ("random_t8", ["--param", "trials=8"])]


def machine():
    """lscpu's model name and the number of logical CPUs, the host name and the load at the start."""
    model = platform.processor() or "unknown"
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "host": platform.node(),
            "load": "%.2f" % os.getloadavg()[0]}


def commit():
    """Short HEAD, with "+ uncommitted changes" when the working tree differs from it."""
    def git(*args):
        return subprocess.run(["git", "-C", SOURCE] + list(args), capture_output=True, text=True).stdout.strip()
    head = git("rev-parse", "--short", "HEAD") or "unknown"
    return head + (" + uncommitted changes" if git("status", "--porcelain", "--untracked-files=no") else "")


class Provenance:
    """OUT/provenance.json: {"campaigns": {stem: record}, "coverage": {name: record}}."""

    def __init__(self, out):
        self.path = os.path.join(out, "provenance.json")
        self.data = {"campaigns": {}, "coverage": {}}
        if os.path.exists(self.path):
            with open(self.path) as f:
                self.data.update(json.load(f))

    def run(self, kind, name, command, stdout=None):
        """Runs \a command, recording it under \a kind / \a name; with \a stdout, its standard output goes
        to that file (through a .partial file renamed only on success)."""
        record = {"command": " ".join(shlex.quote(c) for c in command), "commit": commit(),
                  "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                  "machine": machine()}
        print("+ " + record["command"], flush=True)
        started = time.time()
        if stdout is None:
            code = subprocess.run(command).returncode
        else:
            with open(stdout + ".partial", "w") as f:
                code = subprocess.run(command, stdout=f).returncode
            if code == 0:
                os.replace(stdout + ".partial", stdout)
        record["seconds"] = round(time.time() - started, 1)
        if code != 0:
            sys.exit("make_results: %s %s failed (exit %d)" % (kind, name, code))
        self.data.setdefault(kind, {})[name] = record
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.data, f, indent=1, sort_keys=True)
        os.replace(tmp, self.path)


def run_campaigns(args, provenance):
    for config in args.configs:
        stem = os.path.splitext(os.path.basename(config))[0]
        out = os.path.join(args.out, "logs", stem)
        os.makedirs(out, exist_ok=True)
        for old in glob.glob(os.path.join(out, "*.log")) + glob.glob(os.path.join(out, "*.path")):
            os.remove(old)
        command = shlex.split(args.mpirun) if args.mpirun else []
        command += [args.app, config, "--out", out]
        provenance.run("campaigns", stem, command)


def run_coverage(args, provenance):
    out = os.path.join(args.out, "coverage")
    os.makedirs(out, exist_ok=True)
    for scenario in COVERAGE_SCENARIOS:
        for name, extra in COVERAGE_CONNECTORS:
            csv = os.path.join(out, "%s_%s.csv" % (scenario, name))
            command = [args.coverage_app, os.path.relpath(os.path.join(SOURCE, "scenarios", scenario + ".yaml")),
                       "--connector", name.split("_")[0], "--grid", str(args.coverage_grid),
                       "--seed", "1", "--out", csv] + extra
            provenance.run("coverage", "%s_%s" % (scenario, name), command)


def smoother_studies(path):
    """The studies of \a path: (name, title, arguments) per line "NAME | TITLE | ARGUMENTS"."""
    studies = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = [p.strip() for p in line.split("|")]
            if len(parts) != 3 or not parts[0] or not parts[2]:
                sys.exit("%s:%d: expected NAME | TITLE | ARGUMENTS" % (path, number))
            studies.append((parts[0], parts[1], shlex.split(parts[2])))
    return studies


def run_smoother(args, provenance):
    out = os.path.join(args.out, "smoother")
    os.makedirs(out, exist_ok=True)
    # Merged like the provenance, so that rerunning some studies keeps the others.
    titles_path = os.path.join(out, "titles.json")
    titles = {}
    if os.path.exists(titles_path):
        with open(titles_path) as f:
            titles = json.load(f)
    for name, title, arguments in smoother_studies(args.smoother_studies):
        provenance.run("smoother", name, [args.smoother_app] + arguments, stdout=os.path.join(out, name + ".md"))
        titles[name] = title
        with open(titles_path + ".tmp", "w") as f:
            json.dump(titles, f, indent=1)
        os.replace(titles_path + ".tmp", titles_path)


def run_ocp(args, provenance):
    """formation-ocp on every problem file of scenarios/ocp into OUT/ocp/NAME (summary.json and the rest)."""
    for path in sorted(glob.glob(os.path.join(SOURCE, "scenarios", "ocp", "*.yaml"))):
        name = os.path.splitext(os.path.basename(path))[0]
        provenance.run("ocp", name, [args.ocp_app, os.path.relpath(path), "--out", os.path.join(args.out, "ocp", name)])


def build_database(args):
    logs = sorted(glob.glob(os.path.join(args.out, "logs", "*", "*.log")))
    if not logs:
        sys.exit("make_results: no logs under %s/logs" % args.out)
    converter = shutil.which("ompl_benchmark_statistics")
    if converter is None:
        sys.exit("make_results: ompl_benchmark_statistics not found (Debian package ompl-demos)")
    database = os.path.join(args.out, "benchmarks.db")
    if os.path.exists(database):
        os.remove(database)
    subprocess.run(["/usr/bin/python3", converter] + logs + ["-d", database], check=True,
                   stdout=subprocess.DEVNULL)
    return database


def write_tables(database, path):
    db = sqlite3.connect(database)
    rows = db.execute(
        # Exact solutions only: OMPL's "solved" includes approximate ones.
        "SELECT e.name, p.name, COUNT(*), AVG(r.solved AND NOT COALESCE(r.approximate_solution, 0)), "
        "AVG(r.iterations), AVG(r.time), "
        "GROUP_CONCAT(DISTINCT e.hostname) FROM runs r JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY e.name, p.name ORDER BY e.name, p.name").fetchall()
    with open(path, "w") as f:
        f.write("| experiment | planner | runs | solved | mean iterations | mean time (s) | hosts |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for name, planner, runs, solved, iterations, seconds, hosts in rows:
            iterations = "-" if iterations is None else "%.1f" % iterations
            f.write("| %s | %s | %d | %.0f%% | %s | %.3f | %s |\n" % (
                name, planner.replace("geometric_", ""), runs, 100 * solved, iterations, seconds, hosts))
    print("wrote %s and %s" % (database, path))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--app", default="build/apps/formation-benchmark")
    parser.add_argument("--out", default="results")
    parser.add_argument("--mpirun", default="", help='launcher prefix, e.g. "mpirun -np 4"')
    parser.add_argument("--coverage-app", default="", help="coverage-map program; without it no maps are run")
    parser.add_argument("--coverage-grid", type=int, default=141, help="targets per axis of the coverage maps")
    parser.add_argument("--smoother-app", default="", help="smoother-benchmark; without it no smoother study is run")
    parser.add_argument("--smoother-studies", default=os.path.join(SOURCE, "benchmarks", "configs", "smoother_studies.txt"),
                        help="the smoother studies, one smoother-benchmark run per line")
    parser.add_argument("--ocp-app", default="", help="formation-ocp; without it the optimal-control problems are not run")
    parser.add_argument("--doc", default="", help="write the generated part of this results page (docs/results.md)")
    parser.add_argument("--figures", default="", help="figure directory (default: figures/ next to --doc)")
    parser.add_argument("--no-run", action="store_true", help="only convert the existing logs and maps")
    parser.add_argument("configs", nargs="*")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    provenance = Provenance(args.out)
    if not args.no_run:
        run_campaigns(args, provenance)
        if args.coverage_app:
            run_coverage(args, provenance)
        if args.smoother_app:
            run_smoother(args, provenance)
        if args.ocp_app:
            run_ocp(args, provenance)
    database = build_database(args)
    write_tables(database, os.path.join(args.out, "tables.md"))
    if args.doc:
        figures = args.figures or os.path.join(os.path.dirname(os.path.abspath(args.doc)), "figures")
        subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "write_results.py"),
                        "--db", database, "--provenance", provenance.path,
                        "--coverage", os.path.join(args.out, "coverage"),
                        "--smoother", os.path.join(args.out, "smoother"),
                        "--ocp", os.path.join(args.out, "ocp"),
                        "--seed-results", os.path.join(SOURCE, "benchmarks", "seed_results.json"),
                        "--doc", args.doc, "--figures", figures], check=True)


if __name__ == "__main__":
    main()
