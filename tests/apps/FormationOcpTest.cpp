// formation-ocp's result directory (issue 18, "Results on disk"), as formation-plan's: locked before
// solving, the previous run's files replaced or removed, the run's files listed in summary.json and
// appearing together.
#include <catch2/catch.hpp>

#include "../common/TestFiles.h"

#include <sys/file.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ompl_formation::test::readText;
using ompl_formation::test::visibleFiles;

namespace
{
    struct Run
    {
        int code;
        std::string out, err;
    };

    /** formation-ocp on \a problem with --out \a out; its output files go beside \a out. */
    Run run(const fs::path &problem, const fs::path &out)
    {
        const fs::path log = out.parent_path() / (out.filename().string() + ".log");
        const std::string cmd = std::string(FORMATION_OCP) + " " + problem.string() + " --out " +
                                out.string() + " > " + log.string() + ".out 2> " + log.string() + ".err";
        const int status = std::system(cmd.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(log.string() + ".out"),
                readText(log.string() + ".err")};
    }

    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / "formation_ocp" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    /** DIR/out holding an earlier run's summary.json ("earlier run"). */
    fs::path earlierRun(const fs::path &dir)
    {
        const fs::path out = dir / "out";
        fs::create_directories(out);
        std::ofstream(out / "summary.json") << "earlier run";
        return out;
    }

    /** A three-phase problem that solves in well under a second. */
    const fs::path problem =
        fs::path(FORMATION_SOURCE_DIR) / "tests" / "ocp" / "data" / "straight_sensing.yaml";

}  // namespace

TEST_CASE("formation-ocp: a directory holds one run's results, listed in summary.json", "[apps][hostile]")
{
    const fs::path out = freshDir("one_run") / "out";
    fs::create_directories(out);
    // An earlier run of a problem with more phases, and a file of the user's.
    for (const char *name : {"phase_4.csv", "phase_12.csv", "trajectory.json", "summary.json"})
        std::ofstream(out / name) << "earlier run";
    std::ofstream(out / "notes.txt") << "the user's";
    std::ofstream(out / "phase_x.csv") << "not a result name";
    const Run r = run(problem, out);
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    const std::string summary = readText(out / "summary.json");
    CHECK_THAT(summary, Contains("\"files\": [\"phase_1.csv\", \"phase_2.csv\", \"phase_3.csv\", "
                                 "\"trajectory.json\", \"summary.json\"]"));
    CHECK(visibleFiles(out) == std::vector<std::string>{"notes.txt", "phase_1.csv", "phase_2.csv",
                                                        "phase_3.csv", "phase_x.csv", "summary.json",
                                                        "trajectory.json"});
    CHECK(readText(out / "trajectory.json") != "earlier run");
    CHECK_THAT(r.out, Contains("wrote " + (out / "summary.json").string()));
    // No staging directory or temporary file is left.
    for (const auto &e : fs::directory_iterator(out))
        CHECK((e.path().filename() == ".lock" || e.path().filename().string()[0] != '.'));
}

TEST_CASE("formation-ocp fails at once, before solving, on a locked or unusable output directory",
          "[apps][hostile]")
{
    const fs::path dir = freshDir("locked");
    const fs::path out = earlierRun(dir);
    const int lock = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(lock >= 0);
    REQUIRE(::flock(lock, LOCK_EX | LOCK_NB) == 0);  // as a running formation-ocp holds it
    Run r = run(problem, out);
    ::close(lock);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("another formation-ocp run is writing its results there"));
    CHECK(r.out.find("round 0") == std::string::npos);  // no solve was started
    CHECK(readText(out / "summary.json") == "earlier run");

    // A file where the directory should be: refused before solving as well.
    std::ofstream(dir / "file") << "x";
    r = run(problem, dir / "file");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("output directory '" + (dir / "file").string() + "'"));
    CHECK(r.out.find("round 0") == std::string::npos);
    CHECK(readText(dir / "file") == "x");
}

TEST_CASE("formation-ocp: a bad problem file leaves an existing result directory as it was",
          "[apps][hostile]")
{
    const fs::path out = earlierRun(freshDir("bad_file"));
    const Run r = run(fs::path(FORMATION_SOURCE_DIR) / "tests" / "ocp" / "data" / "bad_nodes.yaml", out);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("bad_nodes.yaml:"));
    CHECK(visibleFiles(out) == std::vector<std::string>{"summary.json"});
    CHECK(readText(out / "summary.json") == "earlier run");
}
