// formation-plan end to end: it solves the default scenario and its written path re-verifies with
// the certified motion validator; bad inputs exit with code 2, their message and no output; a verified
// path keeps its summary fields when no trajectory passes its check.
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include <ompl/base/ScopedState.h>

#include <catch2/catch.hpp>

#include <sys/file.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace ompl_formation;

namespace
{
    struct Run
    {
        int code;
        std::string err;
    };

    Run run(const std::string &args, const fs::path &dir)
    {
        const fs::path errFile = dir / "stderr.txt";
        const std::string cmd =
            std::string(FORMATION_PLAN) + " " + args + " 2> " + errFile.string() + " > /dev/null";
        const int status = std::system(cmd.c_str());
        std::ifstream in(errFile);
        std::stringstream err;
        err << in.rdbuf();
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err.str()};
    }

    std::string readText(const fs::path &file)
    {
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::string scenarioPath(const std::string &name)
    {
        return (fs::path(FORMATION_SOURCE_DIR) / "scenarios" / (name + ".yaml")).string();
    }

    /** Reads path.csv back into a path of \a setup. */
    ompl::geometric::PathGeometric readPath(const FormationSetup &setup, const fs::path &csv)
    {
        std::ifstream in(csv);
        std::string line;
        std::getline(in, line);
        REQUIRE(line == "waypoint,spacecraft,x,y,z,qx,qy,qz,qw");
        ompl::geometric::PathGeometric path(setup.getSpaceInformation());
        const auto &space = *setup.getFormationSpace();
        ompl::base::ScopedState<> state(setup.getStateSpace());
        unsigned int i = 0;
        while (std::getline(in, line))
        {
            std::stringstream row(line);
            std::string cell;
            std::vector<std::string> cells;
            while (std::getline(row, cell, ','))
                cells.push_back(cell);
            REQUIRE(cells.size() == 9);
            REQUIRE(cells[1] == setup.getScenario().spacecraft[i].name);
            space.setPosition(state.get(), i,
                              {std::stod(cells[2]), std::stod(cells[3]), std::stod(cells[4])});
            space.setAttitude(state.get(), i,
                              Eigen::Quaterniond(std::stod(cells[8]), std::stod(cells[5]),
                                                 std::stod(cells[6]), std::stod(cells[7])));
            if (++i == space.getNumSpacecraft())
            {
                path.append(state.get());
                i = 0;
            }
        }
        REQUIRE(i == 0);
        return path;
    }
}  // namespace

TEST_CASE("formation-plan solves the default scenario and the written path re-verifies", "[apps]")
{
    const fs::path dir = freshDir("default");
    const Run r =
        run(scenarioPath("coupled_maneuver") + " --seed 3 --time-limit 60 --out " + dir.string(), dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.err.find("path re-verified") != std::string::npos);
    REQUIRE(fs::exists(dir / "summary.json"));
    REQUIRE(fs::exists(dir / "path.json"));
    const std::string summary = readText(dir / "summary.json");
    CHECK(summary.find("\"solved\": true") != std::string::npos);
    CHECK(summary.find("\"seed\": 3") != std::string::npos);
    // Smoothed by default (auto: scp under zoh, one program per spacecraft), and the trajectory passed
    // the check.
    CHECK(summary.find("\"smoother\": \"scp\"") != std::string::npos);
    CHECK(summary.find("\"decomposition\": \"spacecraft\"") != std::string::npos);
    CHECK(summary.find("\"trajectory_feasible\": true") != std::string::npos);
    CHECK(fs::exists(dir / "trajectory.csv"));
    CHECK(fs::exists(dir / "trajectory.json"));
    // And the viewer of them all (docs/viewer.md; tests/viewer drives it in a browser).
    CHECK(fs::exists(dir / "view.html"));
    CHECK(r.err.find(",view.html,summary.json}") != std::string::npos);

    const FormationSetup setup(ScenarioLoader::load(scenarioPath("coupled_maneuver")));
    const auto path = readPath(setup, dir / "path.csv");
    REQUIRE(path.getStateCount() >= 2);
    // The file's 17 significant digits keep the certified margins.
    CHECK(setup.verifyPath(path).valid);
    ompl::base::ScopedState<> start(setup.getStateSpace()), goal(setup.getStateSpace());
    setup.configuration(false, start.get());
    setup.configuration(true, goal.get());
    CHECK(setup.getStateSpace()->distance(path.getState(0), start.get()) < 1e-9);
    CHECK(setup.getStateSpace()->distance(path.getState(path.getStateCount() - 1), goal.get()) < 1e-9);
}

TEST_CASE("formation-plan reports bad input with exit code 2 and writes nothing", "[apps]")
{
    const fs::path dir = freshDir("bad");
    const fs::path out = dir / "out";
    const fs::path bad = dir / "bad.yaml";
    std::ofstream(bad)
        << "name: bad\ndescription: x\nseed_reference: x\nworkspace: {lower: [0, 0, 0], upper: [1, 1, 1]}\n"
           "spacecraft:\n  - name: a\n    start: {position: [0.5, 0.5, 0.5]}\n"
           "    goal: {position: [0.5, 0.5, 0.5], attitude: {quaternion: [0, 0, 0, 0]}}\n";
    Run r = run(bad.string() + " --out " + out.string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("bad.yaml:8: field 'spacecraft[0].goal.attitude.quaternion'") != std::string::npos);
    CHECK_FALSE(fs::exists(out));

    r = run(scenarioPath("simple_maneuver") + " --planner nosuch --out " + out.string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("unknown planner 'nosuch'; expected one of:") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));

    r = run(scenarioPath("simple_maneuver") + " --param nosuch=1 --out " + out.string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("has no parameter 'nosuch'") != std::string::npos);

    r = run(std::string("--time-limit") + " --out " + out.string(), dir);
    CHECK(r.code == 2);

    r = run(scenarioPath("simple_maneuver") + " --smoother magic --out " + out.string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("--smoother expects") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));

    r = run(scenarioPath("simple_maneuver") + " --decomposition halves --out " + out.string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("--decomposition expects joint or spacecraft") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("formation-plan --decomposition spacecraft: the seed's sweeps, recorded in summary.json", "[apps]")
{
    const fs::path dir = freshDir("sweeps");
    const Run r = run(
        scenarioPath("coupled_maneuver") + " --seed 3 --decomposition spacecraft --out " + dir.string(), dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string summary = readText(dir / "summary.json");
    CHECK(summary.find("\"decomposition\": \"spacecraft\"") != std::string::npos);
    CHECK(summary.find("sweeps of 3 spacecraft") != std::string::npos);
    CHECK(summary.find("\"trajectory_feasible\": true") != std::string::npos);
}

TEST_CASE("formation-plan exits 1 when the problem is not solved in its time limit", "[apps]")
{
    const fs::path dir = freshDir("timeout");
    // A wall across the plane: no planner can solve it, so the run ends at its time limit.
    const Run r = run(std::string(FORMATION_SOURCE_DIR) +
                          "/tests/apps/data/walled_plane.yaml --time-limit 0.2 --out " + dir.string(),
                      dir);
    CHECK(r.code == 1);
    CHECK(fs::exists(dir / "summary.json"));
    CHECK_FALSE(fs::exists(dir / "path.csv"));
}

TEST_CASE("formation-plan --smoother none writes the plan itself, timed on its direct motions", "[apps]")
{
    const fs::path dir = freshDir("none");
    const Run r = run(scenarioPath("simple_maneuver") + " --smoother none --out " + dir.string(), dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.err.find("on its direct motions") != std::string::npos);
    CHECK(r.err.find("/{path.csv,path.json,trajectory.csv,trajectory.json,view.html,summary.json}") !=
          std::string::npos);
    CHECK(fs::exists(dir / "trajectory.csv"));
    CHECK(fs::exists(dir / "trajectory.json"));
    const std::string summary = readText(dir / "summary.json");
    CHECK(summary.find("\"smoother\": \"none\"") != std::string::npos);
    CHECK(summary.find("\"dynamics\": \"zoh\"") != std::string::npos);
    CHECK(summary.find("\"trajectory_feasible\": true") != std::string::npos);
    CHECK(summary.find("\"verified\": true") != std::string::npos);
}

TEST_CASE("formation-plan keeps the verified path's summary when no trajectory passes its check", "[apps]")
{
    // A strongly non-spherical body turning 170 deg in a few 2 s steps: computeOnPath holds the
    // gyroscopic torque at its mid-step value, so the propagated attitude misses the goal and the
    // trajectory check fails, while the planned path itself is valid.
    const fs::path dir = freshDir("no_trajectory");
    const fs::path scenario = dir / "gyroscopic.yaml";
    std::ofstream(scenario)
        << "name: gyroscopic\ndescription: x\nseed_reference: x\n"
           "workspace: {lower: [-5, -5, -5], upper: [5, 5, 5]}\ninertia: [1, 4, 16]\n"
           "spacecraft:\n  - name: a\n    start: {position: [0, 0, 0]}\n"
           "    goal: {position: [1, 0, 0], attitude: {axis: [1, 1, 1], angle_deg: 170}}\n"
           "smoother: {time_step: 2.0}\n";
    const fs::path out = dir / "out";
    const Run r = run(scenario.string() + " --smoother none --out " + out.string(), dir);
    INFO(r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find("path re-verified") != std::string::npos);
    CHECK(r.err.find("not solved; wrote " + out.string() +
                     "/{path.csv,path.json,view.html,summary.json}; no trajectory "
                     "file was written") != std::string::npos);
    CHECK(fs::exists(out / "path.csv"));
    CHECK(fs::exists(out / "path.json"));
    CHECK_FALSE(fs::exists(out / "trajectory.csv"));
    CHECK_FALSE(fs::exists(out / "trajectory.json"));
    const std::string summary = readText(out / "summary.json");
    CHECK(summary.find("\"solved\": false") != std::string::npos);
    CHECK(summary.find("\"verified\": true") != std::string::npos);
    CHECK(summary.find("\"num_waypoints\": 0") == std::string::npos);
    CHECK(summary.find("\"path_length\": null") == std::string::npos);
    CHECK(summary.find("\"trajectory_feasible\": false") != std::string::npos);
    CHECK(summary.find("\"dynamics\": \"zoh\"") != std::string::npos);
}

TEST_CASE("formation-plan on a plane file writes its geometry and margins into path.json", "[apps]")
{
    const fs::path dir = freshDir("plane");
    const Run r = run(scenarioPath("narrow_passage_2d") + " --seed 1 --out " + dir.string(), dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string path = readText(dir / "path.json");
    // narrow_passage_2d.yaml's workspace, safety fraction and two ellipses (seed 3.3, Fig. 3.1(b)).
    for (const char *key : {"\"lower\": [-0.2, -0.2]", "\"upper\": [1.2, 1.2]", "\"safety_margin\": 0.02",
                            "\"center\": [0.2, 0.44]", "\"axes\": [0.5, 0.05]", "\"center\": [0.8, 0.56]"})
        CHECK(path.find(key) != std::string::npos);
    std::size_t margins = 0;
    for (auto at = path.find("\"true_margin\""); at != std::string::npos;
         at = path.find("\"true_margin\"", at + 1))
        ++margins;
    CHECK(margins == 2);  // one series per ellipse
    CHECK(fs::exists(dir / "view.html"));
}

TEST_CASE("formation-plan refuses time limits, ranges and seeds it would not honour", "[apps][hostile]")
{
    const fs::path dir = freshDir("limits");
    const fs::path out = dir / "out";
    const std::string scenario = scenarioPath("simple_maneuver") + " --out " + out.string();
    // Each option and the message it must give (exit 2, nothing written). 1e10 s overflowed the
    // deadline, so planning stopped at once; --seed -1 wrapped to 2^64 - 1 and was recorded as -1;
    // --seed 0 ran as seed 1 while the summary said 0.
    const std::pair<const char *, const char *> cases[] = {
        {"--time-limit 1e10", "--time-limit expects a time in (0, 1e6] s, got 1e+10"},
        {"--time-limit inf", "--time-limit expects a time in (0, 1e6] s, got inf"},
        {"--time-limit 0", "--time-limit expects a time in (0, 1e6] s, got 0"},
        {"--range -5", "--range expects a finite distance >= 0, got -5"},
        {"--seed -1", "--seed expects an integer in [1, 4294967295], got '-1'"},
        {"--seed 0", "--seed expects an integer in [1, 4294967295], got '0'"},
        {"--seed 4294967296", "--seed expects an integer in [1, 4294967295], got '4294967296'"}};
    for (const auto &[option, message] : cases)
    {
        const Run r = run(scenario + " " + option, dir);
        INFO(option);
        CHECK(r.code == 2);
        CHECK_THAT(r.err, Catch::Matchers::Contains(message));
    }
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("formation-plan: a directory holds one run's results, listed in summary.json", "[apps][hostile]")
{
    const fs::path dir = freshDir("one_run");
    const fs::path out = dir / "out";
    Run r = run(scenarioPath("simple_maneuver") + " --smoother none --out " + out.string(), dir);
    REQUIRE(r.code == 0);
    CHECK(fs::exists(out / "trajectory.json"));
    CHECK(readText(out / "summary.json")
              .find("\"files\": [\"path.csv\", \"path.json\", \"trajectory.csv\", \"trajectory.json\", "
                    "\"view.html\", \"summary.json\"]") != std::string::npos);
    // A plane run writes no trajectory: the formation run's trajectory files must not stay beside it.
    r = run(scenarioPath("narrow_passage_2d") + " --out " + out.string(), dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_FALSE(fs::exists(out / "trajectory.json"));
    CHECK_FALSE(fs::exists(out / "trajectory.csv"));
    CHECK(readText(out / "summary.json")
              .find("\"files\": [\"path.csv\", \"path.json\", \"view.html\", \"summary.json\"]") !=
          std::string::npos);
    CHECK(readText(out / "summary.json").find("\"kind\": \"plane\"") != std::string::npos);
    // Nothing but the results, the hidden lock file and no leftover temporary file.
    for (const auto &e : fs::directory_iterator(out))
        CHECK((e.path().filename() == ".lock" || e.path().filename().string().find('.') != 0));
}

TEST_CASE("formation-plan fails at once, before planning, on a locked or unusable output directory",
          "[apps][hostile]")
{
    const fs::path dir = freshDir("locked");
    const fs::path out = dir / "out";
    fs::create_directories(out);
    const int lock = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(lock >= 0);
    REQUIRE(::flock(lock, LOCK_EX | LOCK_NB) == 0);  // as a running formation-plan holds it
    Run r = run(scenarioPath("simple_maneuver") + " --out " + out.string(), dir);
    ::close(lock);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains("another formation-plan run is writing its results there"));
    CHECK(r.err.find("planning with") == std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));

    // A file where the directory should be: refused before planning as well.
    std::ofstream(dir / "file") << "x";
    r = run(scenarioPath("simple_maneuver") + " --out " + (dir / "file").string(), dir);
    CHECK(r.code == 2);
    CHECK(r.err.find("planning with") == std::string::npos);
}

TEST_CASE("formation-plan --threads is checked", "[apps][hostile]")
{
    const fs::path dir = freshDir("threads");
    for (const char *bad : {"-1", "1025", "two"})
    {
        const Run r = run(
            scenarioPath("three_spacecraft") + " --threads " + bad + " --out " + (dir / "x").string(), dir);
        INFO(bad << ": " << r.err);
        CHECK(r.code == 2);
        CHECK(r.err.find("--threads") != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "x"));
    }
}

#ifdef FORMATION_MPIRUN
TEST_CASE(
    "formation-plan under mpirun -np 2: one smoothing shared by the ranks, the trajectory of one process",
    "[apps]")
{
    // Each rank solves the programs of its own spacecraft (ScpSmoother with MpiSpacecraftExchange); rank
    // 0 alone writes. The written trajectory is the single process's, byte for byte.
    const fs::path dir = freshDir("mpi");
    const std::string scenario = scenarioPath("formation_shape_change") + " --threads 1";
    const Run alone = run(scenario + " --out " + (dir / "alone").string(), dir);
    INFO(alone.err);
    REQUIRE(alone.code == 0);
    const std::string cmd = std::string(FORMATION_MPIRUN) + " --allow-run-as-root --oversubscribe -np 2 " +
                            FORMATION_PLAN + " " + scenario + " --out " + (dir / "shared").string() + " 2> " +
                            (dir / "mpi_stderr.txt").string() + " > /dev/null";
    const int status = std::system(cmd.c_str());
    INFO(readText(dir / "mpi_stderr.txt"));
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    CHECK(readText(dir / "shared" / "summary.json").find("\"processes\": 2") != std::string::npos);
    CHECK(readText(dir / "alone" / "summary.json").find("\"processes\": 1") != std::string::npos);
    const std::string trajectory = readText(dir / "alone" / "trajectory.csv");
    CHECK(trajectory.size() > 1000);
    CHECK(readText(dir / "shared" / "trajectory.csv") == trajectory);
}
#endif
