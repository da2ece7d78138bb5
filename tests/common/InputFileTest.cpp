// InputFile: what is not a regular file of bounded size is refused before it is read (issue 18).
#include "ompl_formation/common/InputFile.h"
#include "ompl_formation/common/ScenarioError.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace ompl_formation;
using Catch::Matchers::Contains;

namespace
{
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / "input_file";
        fs::create_directories(dir);
        const fs::path file = dir / name;
        fs::remove_all(file);
        return file;
    }
}  // namespace

TEST_CASE("InputFile reads a regular file whole", "[common][hostile]")
{
    const fs::path file = scratch("ok.txt");
    std::ofstream(file) << "abc\n";
    CHECK(InputFile::read(file.string()) == "abc\n");
    CHECK(InputFile::read(file.string(), 4) == "abc\n");
}

TEST_CASE("InputFile refuses a directory", "[common][hostile]")
{
    CHECK_THROWS_WITH(InputFile::read(FORMATION_SOURCE_DIR), Contains("expected a file, got a directory"));
}

TEST_CASE("InputFile refuses /dev/zero and FIFOs instead of reading without end", "[common][hostile]")
{
    CHECK_THROWS_WITH(InputFile::read("/dev/zero"), Contains("/dev/zero: expected a regular file"));
    const fs::path fifo = scratch("fifo");
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_WITH(InputFile::read(fifo.string()), Contains("expected a regular file"));
}

TEST_CASE("InputFile refuses a file above the size limit", "[common][hostile]")
{
    const fs::path file = scratch("big.txt");
    std::ofstream(file) << "abcde";
    CHECK_THROWS_WITH(InputFile::read(file.string(), 4), Contains("larger than 4 bytes"));
    // The default limit: one byte past 8 MiB.
    {
        std::ofstream out(file);
        out << std::string(InputFile::maxBytes + 1, 'x');
    }
    CHECK_THROWS_AS(InputFile::read(file.string()), ScenarioError);
}

TEST_CASE("InputFile names a missing file", "[common][hostile]")
{
    CHECK_THROWS_WITH(InputFile::read("/nonexistent/x.yaml"),
                      Contains("/nonexistent/x.yaml: cannot open the file: No such file or directory"));
}
