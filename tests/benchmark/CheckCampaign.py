#!/usr/bin/python3
"""App-level checks of formation-benchmark, through Debian's ompl_benchmark_statistics (ompl-demos),
which turns OMPL logs into the SQLite database Planner Arena loads.

Cases: smoke (ci_smoke.cfg gives a whole log whose database has every run with its seed),
savepaths (save_paths = all and shortest write OMPL's path files, checked against the log),
interrupt (SIGINT leaves no final log, and a .partial the converter reads), badparam (bad planner
parameters are errors naming FILE:LINE, exit 2), mpi (a 2-rank campaign has the same per-run
solved flags and iteration counts as a 1-rank one with the same seeds), omplapp (a config written in
OMPL.app's style runs, its log lands in its output directory, converts, and merges with ci_smoke's
into one database whose experiments share their columns), plannerarena (that database loads and plots
in Planner Arena, driven headless by CheckPlannerArena.R), hostile (limits, values and output places
that must fail before any run, naming file and line). Exit 77 = skipped."""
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


def omplapp_style(args, work):
    """Runs tests/benchmark/data/omplapp_style.cfg from a copy in \a work (its scenario made absolute,
    its output directory kept relative to it) and ci_smoke.cfg; returns the merged database."""
    source = os.path.join(args.source, "tests/benchmark/data/omplapp_style.cfg")
    config = os.path.join(work, "omplapp_style.cfg")
    with open(source) as f, open(config, "w") as g:
        for line in f:
            if line.startswith("scenario="):
                line = "scenario=%s/scenarios/narrow_passage_2d.yaml   # absolute in the copy\n" % args.source
            g.write(line)
    shutil.rmtree(os.path.join(work, "omplapp_out"), ignore_errors=True)
    result = run_app(args, [args.app, config, "--quiet"])
    if result.returncode != 0:
        fail("omplapp_style.cfg: exit %d\n%s" % (result.returncode, result.stderr))
    log = os.path.join(work, "omplapp_out", "omplapp_style.log")
    if not os.path.exists(log):
        fail("expected the log in the config's output directory: %s; have %s" % (log, os.listdir(work)))
    smoke_result = run_app(args, [args.app, os.path.join(args.source, "benchmarks/configs/ci_smoke.cfg"),
                                  "--out", work, "--quiet"])
    if smoke_result.returncode != 0:
        fail("ci_smoke.cfg: exit %d\n%s" % (smoke_result.returncode, smoke_result.stderr))
    database = os.path.join(work, "merged.db")
    return to_database([log, os.path.join(work, "ci_smoke.log")], database), database


def omplapp(args, work):
    converter()
    db, _ = omplapp_style(args, work)
    names = {row[0] for row in db.execute(
        "SELECT DISTINCT p.name FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
        "JOIN experiments e ON r.experimentid = e.id WHERE e.name = 'omplapp_style'")}
    expected = {"geometric_" + n for n in ("RRTConnect", "rrtconnect_short", "RRTConnect_2", "obprm", "LazyPRMstar",
                                           "LBTRRT", "FMT", "SPARS", "ConnectorRRT")}
    if names != expected:
        fail("planners of omplapp_style: expected %s, got %s" % (sorted(expected), sorted(names)))
    runs = db.execute("SELECT COUNT(*) FROM runs r JOIN experiments e ON r.experimentid = e.id "
                      "WHERE e.name = 'omplapp_style'").fetchone()[0]
    if runs != 2 * len(expected):
        fail("expected %d runs, got %d" % (2 * len(expected), runs))
    # The renamed instances carry their own parameters in their planner configuration.
    for name, value in (("rrtconnect_short", "range = 0.05"), ("RRTConnect_2", "range = 0.5")):
        settings = db.execute("SELECT settings FROM plannerConfigs WHERE name = ?", ("geometric_" + name,)).fetchone()
        if settings is None or value not in settings[0]:
            fail("%s: expected '%s' in its planner configuration, got %s" % (name, value, settings))
    # One set of experiment columns for both configs, none of them empty: Planner Arena's plots need it.
    columns = [row[1] for row in db.execute("PRAGMA table_info(experiments)")]
    extra = columns[12:]
    if sorted(extra) != ["num_constraints", "num_dimensions", "num_ranks", "num_spacecraft"]:
        fail("experiment parameters: expected num_constraints, num_dimensions, num_ranks, num_spacecraft, got %s"
             % extra)
    for column in extra:
        if db.execute("SELECT COUNT(*) FROM experiments WHERE %s IS NULL" % column).fetchone()[0]:
            fail("experiment parameter %s is empty for one of the merged experiments" % column)
    print("OK: the OMPL.app-style config ran %d runs of %d planners into its output directory; merged with "
          "ci_smoke, the experiments share the columns %s" % (runs, len(expected), extra))


def plannerarena_app(args, work):
    """Planner Arena's R app: Debian's ompl-plannerarena if installed, else the package's files
    fetched with apt-get download (its dependency r-cran-v8 may not install next to another nodejs)."""
    if os.path.exists(os.path.join(args.plannerarena, "server.R")):
        return args.plannerarena
    unpacked = os.path.join(work, "deb", "usr/share/ompl/plannerarena")
    if not os.path.exists(os.path.join(unpacked, "server.R")):
        os.makedirs(os.path.join(work, "deb"), exist_ok=True)
        fetched = subprocess.run(["apt-get", "download", "ompl-plannerarena"], cwd=work, capture_output=True, text=True)
        debs = [f for f in os.listdir(work) if f.startswith("ompl-plannerarena_") and f.endswith(".deb")]
        if fetched.returncode != 0 or not debs:
            print("SKIP: Planner Arena not in %s and apt-get download ompl-plannerarena failed:\n%s"
                  % (args.plannerarena, fetched.stderr))
            sys.exit(SKIP)
        subprocess.run(["dpkg", "-x", os.path.join(work, debs[0]), os.path.join(work, "deb")], check=True)
    return unpacked


def plannerarena(args, work):
    converter()
    rscript = shutil.which("Rscript")
    if rscript is None or subprocess.run([rscript, "-e", "for (p in c('shiny','dplyr','dbplyr','tidyr','ggplot2',"
                                          "'RSQLite')) library(p, character.only = TRUE)"],
                                         capture_output=True).returncode != 0:
        print("SKIP: R with shiny, dplyr, dbplyr, tidyr, ggplot2 and RSQLite is needed (Debian's r-cran-*)")
        sys.exit(SKIP)
    app = plannerarena_app(args, work)
    _, database = omplapp_style(args, work)
    check = os.path.join(os.path.dirname(os.path.abspath(__file__)), "CheckPlannerArena.R")
    # The same check must fail on the columns the old logs had (a planner parameter of one experiment only).
    old = os.path.join(work, "old.db")
    shutil.copy(database, old)
    with sqlite3.connect(old) as db:
        db.execute("ALTER TABLE experiments ADD COLUMN direct_connector VARCHAR(512)")
        db.execute("UPDATE experiments SET direct_connector = 'direct' WHERE name = 'ci_smoke'")
    result = subprocess.run([rscript, check, app, database, old], capture_output=True, text=True)
    lines = [line for line in result.stdout.splitlines() if "overall performance" in line]
    if (result.returncode != 0 or len(lines) != 4 or
            "old.db: omplapp_style: overall performance of 9 planners: missing value where TRUE/FALSE needed"
            not in result.stdout):
        fail("Planner Arena on the merged database (merged.db must plot, old.db must not):\n%s\n%s"
             % (result.stdout, result.stderr[-3000:]))
    print("OK: Planner Arena (%s) plots the overall performance of both merged experiments:\n  %s"
          % (app, "\n  ".join(lines)))


def hostile(args, work):
    """Issue 18: what must fail at once (exit 2, FILE:LINE, before any run or file)."""
    blocker = os.path.join(work, "blocker")
    with open(blocker, "w") as f:
        f.write("a file where a directory is asked for\n")
    cases = {
        "inf.cfg": ([], "time_limit = inf", ":4: field 'benchmark.time_limit'"),
        "huge.cfg": ([], "time_limit = 1e10", ":4: field 'benchmark.time_limit'"),
        "range.cfg": (["rrtconnect=", "rrtconnect.range = abc"], None,
                      ":9: field 'planner.rrtconnect.range': planner 'rrtconnect': parameter 'range': expected a number"),
        "negative.cfg": (["connectorrrt=", "connectorrrt.range = -1"], None,
                         ":9: field 'planner.connectorrrt.range'"),
        "file.cfg": ([], "output = blocker", ":4: field 'benchmark.output'"),
        "under.cfg": ([], "output = blocker/sub", ":4: field 'benchmark.output'"),
    }
    for name, (planners, extra, expected) in cases.items():
        config = os.path.join(work, name)
        write_config(config, args.source, 1, 1.0, planners or ["rrtconnect="])
        if extra:
            with open(config) as f:
                text = f.read().replace("[benchmark]\n", "[benchmark]\n%s\n" % extra, 1)
            with open(config, "w") as f:
                f.write(text)
        start = time.time()
        result = run_app(args, [args.app, config])
        if result.returncode != 2 or config + expected not in result.stderr:
            fail("%s: expected exit 2 and '%s', got %d:\n%s" % (name, config + expected, result.returncode,
                                                                 result.stderr))
        if "run 1/" in result.stderr or time.time() - start > 10:
            fail("%s: failed only after running" % name)
    partial = [f for _, _, files in os.walk(work) for f in files if f.endswith(".partial")]
    if partial:
        fail("left .partial files: %s" % partial)
    # A log under an existing directory of its name fails before the campaign too.
    config = os.path.join(work, "taken.cfg")
    write_config(config, args.source, 1, 1.0, ["rrtconnect="])
    os.makedirs(os.path.join(work, "taken.log"), exist_ok=True)
    result = run_app(args, [args.app, config])
    if result.returncode != 2 or "is an existing directory" not in result.stderr or "run 1/" in result.stderr:
        fail("a log path that is a directory: exit %d\n%s" % (result.returncode, result.stderr))
    # "sub/" and ".." are directories: the log goes there, whole.
    for value, where in (("sub/", os.path.join(work, "sub")), ("..", os.path.dirname(work))):
        config = os.path.join(work, "placed.cfg")
        write_config(config, args.source, 1, 0.2, ["rrtconnect="])
        with open(config) as f:
            text = f.read().replace("[benchmark]\n", "[benchmark]\noutput = %s\n" % value, 1)
        with open(config, "w") as f:
            f.write(text)
        log = os.path.join(where, "placed.log")
        if os.path.exists(log):
            os.remove(log)
        result = run_app(args, [args.app, config, "--quiet"])
        if result.returncode != 0 or not os.path.exists(log) or os.path.exists(log + ".partial"):
            fail("output = %s: exit %d, expected %s\n%s" % (value, result.returncode, log, result.stderr))
        os.remove(log)
    print("OK: infinite and huge time limits, bad parameter values and unusable output places fail at once "
          "with FILE:LINE; output = sub/ and .. place the log")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--app", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--plannerarena", default="/usr/share/ompl/plannerarena")
    parser.add_argument("case", choices=["smoke", "interrupt", "badparam", "savepaths", "mpi", "omplapp",
                                         "plannerarena", "hostile"])
    args = parser.parse_args()
    work = os.path.join(args.work, args.case)
    os.makedirs(work, exist_ok=True)
    globals()[args.case](args, work)


if __name__ == "__main__":
    main()
