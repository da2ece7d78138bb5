#!/usr/bin/python3
"""App-level checks of formation-benchmark, through Debian's ompl_benchmark_statistics (ompl-demos),
which turns OMPL logs into the SQLite database Planner Arena loads.

Cases: smoke (ci_smoke.cfg gives a whole log whose database has every run with its seed),
savepaths (save_paths = all and shortest write OMPL's path files, checked against the log),
interrupt (SIGINT leaves no final log, and a .partial the converter reads), badparam (bad planner
parameters are errors naming FILE:LINE, exit 2), mpi (a 2-rank campaign has the same per-run
solved flags and iteration counts as a 1-rank one with the same seeds). Exit 77 = skipped."""
import argparse
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time

SKIP = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def converter():
    path = shutil.which("ompl_benchmark_statistics") or shutil.which("ompl_benchmark_statistics.py")
    if path is None:
        print("SKIP: ompl_benchmark_statistics not found (Debian package ompl-demos; `make test` installs it)")
        sys.exit(SKIP)
    return path


def to_database(logs, database):
    if os.path.exists(database):
        os.remove(database)
    result = subprocess.run(["/usr/bin/python3", converter()] + logs + ["-d", database],
                            capture_output=True, text=True)
    if result.returncode != 0:
        fail("ompl_benchmark_statistics failed on %s:\n%s%s" % (logs, result.stdout, result.stderr))
    return sqlite3.connect(database)


def runs_of(db):
    """(planner, seed) -> (solved, iterations) over every run of the database."""
    rows = db.execute("SELECT p.name, r.seed, r.solved, r.iterations FROM runs r "
                      "JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
    table = {}
    for name, seed, solved, iterations in rows:
        if (name, seed) in table:
            fail("seed %s of %s run twice" % (seed, name))
        table[(name, seed)] = (solved, iterations)
    return table


def write_config(path, source, runs, time_limit, planner_lines, save_paths="none"):
    with open(path, "w") as f:
        f.write("[problem]\nscenario = %s/scenarios/narrow_passage_2d.yaml\n" % source)
        f.write("[benchmark]\ntime_limit = %s\nrun_count = %d\nseed = 5\n" % (time_limit, runs))
        if save_paths != "none":  # a line only when asked for: badparam's errors name fixed line numbers
            f.write("save_paths = %s\n" % save_paths)
        f.write("[planner]\n" + "".join(line + "\n" for line in planner_lines))


def run_app(args, command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, **kwargs)


def smoke(args, work):
    config = os.path.join(args.source, "benchmarks/configs/ci_smoke.cfg")
    result = run_app(args, [args.app, config, "--out", work])
    if result.returncode != 0:
        fail("exit %d\n%s" % (result.returncode, result.stderr))
    log = os.path.join(work, "ci_smoke.log")
    if not os.path.exists(log) or os.path.exists(log + ".partial"):
        fail("expected %s and no .partial" % log)
    if "run 4/4" not in result.stderr:
        fail("no progress display on stderr:\n" + result.stderr)
    db = to_database([log], os.path.join(work, "ci_smoke.db"))
    table = runs_of(db)
    planners = sorted({name for name, _ in table})
    if len(planners) != 2 or sorted(table) != sorted((p, s) for p in planners for s in (1, 2)):
        fail("expected 2 planners x seeds 1, 2; got %s" % sorted(table))
    for key, (solved, iterations) in table.items():
        if solved not in (0, 1) or iterations is None or iterations <= 0:
            fail("run %s: solved %s, iterations %s" % (key, solved, iterations))
    spacecraft, constraints = db.execute("SELECT num_spacecraft, num_constraints FROM experiments").fetchone()
    if spacecraft != 0 or constraints != 2:
        fail("experiment parameters: num_spacecraft %s, num_constraints %s" % (spacecraft, constraints))
    print("OK: %d runs in the database, planners %s" % (len(table), planners))


def interrupt(args, work):
    converter()
    config = os.path.join(work, "long.cfg")
    write_config(config, args.source, 100000, 1.0, ["rrtconnect="])
    log = os.path.join(work, "long.log")
    for stale in (log, log + ".partial"):
        if os.path.exists(stale):
            os.remove(stale)
    process = subprocess.Popen([args.app, config, "--out", work, "--quiet"], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 30
    while not os.path.exists(log + ".partial") and time.time() < deadline and process.poll() is None:
        time.sleep(0.05)
    time.sleep(0.3)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=30)
    if process.returncode != 130:
        fail("expected exit 130 after SIGINT, got %d\n%s" % (process.returncode, stderr))
    if os.path.exists(log):
        fail("an interrupted campaign left a log under the final name")
    table = runs_of(to_database([log + ".partial"], os.path.join(work, "long.db")))
    if not table:
        fail("the .partial log holds no run")
    print("OK: interrupted campaign kept %d finished runs in %s.partial; %s" % (len(table), log, stderr.strip()))


def badparam(args, work):
    cases = {"param.cfg": (["connectorrrt=", "connectorrrt.conector = direct"], ":9: field 'planner.connectorrrt.conector'"),
             "value.cfg": (["connectorrrt=", "connectorrrt.connector = sideways"], ":9:"),
             "planner.cfg": (["rrtconect="], ":8: field 'planner.rrtconect': unknown planner")}
    for name, (lines, expected) in cases.items():
        config = os.path.join(work, name)
        write_config(config, args.source, 1, 1.0, lines)
        result = run_app(args, [args.app, config, "--out", work])
        if result.returncode != 2 or config + expected not in result.stderr:
            fail("%s: expected exit 2 and '%s', got %d:\n%s" % (name, config + expected, result.returncode,
                                                                 result.stderr))
    result = run_app(args, [args.app, os.path.join(work, "missing.cfg")])
    if result.returncode != 2:
        fail("missing config: exit %d" % result.returncode)
    print("OK: bad parameters, values and planners are exit-2 errors naming FILE:LINE")


def read_path(path):
    """A PathGeometric::printAsMatrix file: one state per line."""
    with open(path) as f:
        return [[float(v) for v in line.split()] for line in f if line.strip()]


def savepaths(args, work):
    """save_paths = all writes one file per run, starting at the start and ending at the goal;
    save_paths = shortest one file per planner, the shortest exact solution of its runs."""
    planners = ["potential = connectorrrt", "potential.connector = potential", "rrtconnect="]
    for mode in ("all", "shortest"):
        directory = os.path.join(work, mode)
        shutil.rmtree(directory, ignore_errors=True)
        config = os.path.join(work, mode + ".cfg")
        write_config(config, args.source, 3, 5.0, planners, mode)
        result = run_app(args, [args.app, config, "--out", directory, "--quiet"])
        if result.returncode != 0:
            fail("save_paths = %s: exit %d\n%s" % (mode, result.returncode, result.stderr))
        files = sorted(f for f in os.listdir(directory) if f.endswith(".path"))
        expected = (["%s.%s.seed%d.path" % (mode, p, s) for p in ("ConnectorRRT_potential", "RRTConnect")
                     for s in (5, 6, 7)] if mode == "all" else
                    ["%s.%s.shortest.path" % (mode, p) for p in ("ConnectorRRT_potential", "RRTConnect")])
        if files != sorted(expected):
            fail("save_paths = %s: expected %s, got %s" % (mode, sorted(expected), files))
        lengths = {}
        for name in files:
            states = read_path(os.path.join(directory, name))
            if len(states) < 2 or states[0] != [0.0, 0.0] or states[-1] != [1.0, 1.0]:
                fail("%s: expected a path from (0, 0) to (1, 1), got %s" % (name, states[:1] + states[-1:]))
            lengths[name.split(".")[1]] = sum(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
                                             for a, b in zip(states, states[1:]))
        if mode == "shortest":
            db = to_database([os.path.join(directory, mode + ".log")], os.path.join(work, "shortest.db"))
            for planner, length in lengths.items():
                best = db.execute("SELECT MIN(r.solution_length) FROM runs r JOIN plannerConfigs p ON "
                                  "r.plannerid = p.id WHERE p.name = ? AND r.solved = 1",
                                  ("geometric_" + planner,)).fetchone()[0]
                # The log keeps 6 significant digits.
                if best is None or abs(best - length) > 1e-5 * max(1.0, best):
                    fail("%s: saved path of length %s, shortest run in the log %s" % (planner, length, best))
    print("OK: save_paths = all wrote one path per run, shortest the shortest run's path per planner")


def mpi(args, work):
    converter()
    config = os.path.join(work, "ranks.cfg")
    write_config(config, args.source, 5, 5.0, ["potential = connectorrrt", "potential.connector = potential",
                                               "rrtconnect="])
    one, two = os.path.join(work, "one"), os.path.join(work, "two")
    for directory in (one, two):
        shutil.rmtree(directory, ignore_errors=True)
    launcher = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np"]
    for np, directory in (("1", one), ("2", two)):
        result = run_app(args, launcher + [np, args.app, config, "--out", directory, "--quiet"])
        if result.returncode != 0:
            fail("mpirun -np %s: exit %d\n%s%s" % (np, result.returncode, result.stdout, result.stderr))
    single = [os.path.join(one, "ranks.log")]
    ranked = [os.path.join(two, "ranks.rank%d.log" % r) for r in (0, 1)]
    for log in single + ranked:
        if not os.path.exists(log):
            fail("missing " + log + "; have " + str(os.listdir(os.path.dirname(log))))
    a = runs_of(to_database(single, os.path.join(work, "one.db")))
    b = runs_of(to_database(ranked, os.path.join(work, "two.db")))
    if len(a) != 10 or a != b:
        fail("1-rank and 2-rank campaigns differ:\n%s\n%s" % (sorted(a.items()), sorted(b.items())))
    print("OK: 2 ranks gave the same %d runs (solved, iterations by planner and seed) as 1" % len(a))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--app", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("case", choices=["smoke", "interrupt", "badparam", "savepaths", "mpi"])
    args = parser.parse_args()
    work = os.path.join(args.work, args.case)
    os.makedirs(work, exist_ok=True)
    globals()[args.case](args, work)


if __name__ == "__main__":
    main()
