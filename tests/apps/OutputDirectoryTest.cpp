// OutputDirectory: one run's results in a directory, whole, under a lock taken before any work
// (issue 18).
#include "support/OutputDirectory.h"

#include "../common/TestFiles.h"

#include <catch2/catch.hpp>

#include <sys/file.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ompl_formation::apps::OutputDirectory;
using ompl_formation::test::visibleFiles;

namespace
{
    const std::vector<std::string> names{"a.csv", "b.json", "summary.json"};

    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / "output_directory" / name;
        fs::remove_all(dir);
        return dir;
    }

    void write(const fs::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
    }

    std::string read(const fs::path &file)
    {
        std::ifstream in(file);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }

}  // namespace

TEST_CASE("OutputDirectory: files appear only at commit, the summary with them", "[apps][hostile]")
{
    const fs::path dir = freshDir("commit");
    OutputDirectory out(dir.string(), "test", names, "summary.json");
    CHECK(fs::is_directory(out.staging()));
    write(fs::path(out.staging()) / "a.csv", "1");
    write(fs::path(out.staging()) / "summary.json", "{}");
    CHECK(visibleFiles(dir).empty());
    CHECK(out.stagedFiles() == std::vector<std::string>{"a.csv", "summary.json"});
    out.commit();
    CHECK(visibleFiles(dir) == std::vector<std::string>{"a.csv", "summary.json"});
    CHECK_FALSE(fs::exists(out.staging()));
}

TEST_CASE("OutputDirectory: an earlier run's files that this run did not write are removed",
          "[apps][hostile]")
{
    const fs::path dir = freshDir("stale");
    fs::create_directories(dir);
    write(dir / "a.csv", "old");
    write(dir / "b.json", "old");
    write(dir / "summary.json", "old");
    write(dir / "notes.txt", "the user's");  // not a result name: kept
    {
        OutputDirectory out(dir.string(), "test", names, "summary.json");
        write(fs::path(out.staging()) / "a.csv", "new");
        write(fs::path(out.staging()) / "summary.json", "new");
        out.commit();
    }
    CHECK(visibleFiles(dir) == std::vector<std::string>{"a.csv", "notes.txt", "summary.json"});
    CHECK(read(dir / "a.csv") == "new");
    CHECK(read(dir / "summary.json") == "new");
}

TEST_CASE("OutputDirectory: without commit (an error, a full disk) the directory is left as it was",
          "[apps][hostile]")
{
    const fs::path dir = freshDir("abandon");
    fs::create_directories(dir);
    write(dir / "a.csv", "old");
    std::string staging;
    {
        OutputDirectory out(dir.string(), "test", names, "summary.json");
        staging = out.staging();
        write(fs::path(staging) / "a.csv", "new");
    }
    CHECK_FALSE(fs::exists(staging));
    CHECK(visibleFiles(dir) == std::vector<std::string>{"a.csv"});
    CHECK(read(dir / "a.csv") == "old");
}

TEST_CASE("OutputDirectory: a second writer fails at once while the first holds the lock", "[apps][hostile]")
{
    const fs::path dir = freshDir("lock");
    {
        OutputDirectory first(dir.string(), "test", names, "summary.json");
        CHECK_THROWS_WITH(OutputDirectory(dir.string(), "test", names, "summary.json"),
                          Contains("another test run is writing its results there"));
    }
    // Released with the first: a third one gets it.
    CHECK_NOTHROW(OutputDirectory(dir.string(), "test", names, "summary.json"));
}

TEST_CASE("OutputDirectory: a killed run's staging directory is removed by the next run", "[apps][hostile]")
{
    const fs::path dir = freshDir("killed");
    fs::create_directories(dir / ".staging-abc123");
    write(dir / ".staging-abc123" / "a.csv", "half");
    OutputDirectory out(dir.string(), "test", names, "summary.json");
    CHECK_FALSE(fs::exists(dir / ".staging-abc123"));
}

TEST_CASE("OutputDirectory: a path that cannot be a directory is refused before any work", "[apps][hostile]")
{
    const fs::path dir = freshDir("file");
    fs::create_directories(dir.parent_path());
    write(dir, "a file in the way");
    CHECK_THROWS_WITH(OutputDirectory(dir.string(), "test", names, "summary.json"),
                      Contains("output directory '" + dir.string() + "'"));
    CHECK_THROWS_WITH(OutputDirectory((dir / "sub").string(), "test", names, "summary.json"),
                      Contains("cannot create output directory"));
}

TEST_CASE("OutputDirectory: result names given by a rule (formation-ocp's phase_K.csv)", "[apps][hostile]")
{
    const fs::path dir = freshDir("rule");
    fs::create_directories(dir);
    for (const char *name : {"phase_1.csv", "phase_2.csv", "phase_3.csv", "summary.json", "notes.txt"})
        write(dir / name, "old");
    {
        OutputDirectory out(
            dir.string(), "test",
            [](const std::string &name) { return name.rfind("phase_", 0) == 0 || name == "summary.json"; },
            "summary.json");
        write(fs::path(out.staging()) / "phase_1.csv", "new");
        write(fs::path(out.staging()) / "summary.json", "new");
        out.commit();
    }
    // The earlier run's phase_2.csv and phase_3.csv are gone; the user's file stays.
    CHECK(visibleFiles(dir) == std::vector<std::string>{"notes.txt", "phase_1.csv", "summary.json"});
    CHECK(read(dir / "phase_1.csv") == "new");
}
