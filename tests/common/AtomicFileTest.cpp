// AtomicFile: unique temporary names, so that two writers of one path never share or mix one file.
#include "ompl_formation/common/AtomicFile.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using ompl_formation::AtomicFile;

namespace
{
    fs::path freshDir()
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / "atomic_file";
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::size_t entries(const fs::path &dir)
    {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
    }
}  // namespace

TEST_CASE("AtomicFile: two writers of one path at once each write their own temporary file",
          "[common][hostile]")
{
    const fs::path dir = freshDir();
    const std::string path = (dir / "x.json").string();
    {
        AtomicFile a(path), b(path);
        CHECK(entries(dir) == 2);  // two distinct partial files, neither the final name
        a.stream() << "first";
        b.stream() << "second";
        a.commit();
        b.commit();
    }
    // The last commit wins whole; no partial file is left.
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str() == "second");
    CHECK(entries(dir) == 1);
}

TEST_CASE("AtomicFile: an uncommitted writer leaves nothing", "[common][hostile]")
{
    const fs::path dir = freshDir();
    {
        AtomicFile a((dir / "x.json").string());
        a.stream() << "lost";
    }
    CHECK(entries(dir) == 0);
}

TEST_CASE("AtomicFile: a write that fails is reported at commit and leaves nothing", "[common][hostile]")
{
    const fs::path dir = freshDir();
    {
        AtomicFile a((dir / "x.json").string());
        a.stream().setstate(std::ios::badbit);  // as a full disk leaves the stream
        CHECK_THROWS_WITH(a.commit(), Catch::Matchers::Contains("failed"));
    }
    CHECK(entries(dir) == 0);
}
