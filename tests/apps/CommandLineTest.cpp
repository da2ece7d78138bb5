// CommandLine: the programs' shared command line (positional arguments, --help, exit code 2) and the
// one mapping of a program's errors to its exit code.
#include "support/CommandLine.h"

#include "ompl_formation/common/ScenarioError.h"

#include <catch2/catch.hpp>

#include <stdexcept>

namespace po = boost::program_options;
using ompl_formation::apps::CommandLine;

namespace
{
    /** Parses \a args (after the program name) with a --flag option; returns parse()'s code. */
    int parse(const CommandLine &line, std::vector<std::string> args, po::variables_map &vm)
    {
        args.insert(args.begin(), "program");
        std::vector<char *> argv;
        for (std::string &a : args)
            argv.push_back(a.data());
        po::options_description visible("Options");
        visible.add_options()("help,h", "help")("flag", po::value<int>(), "a number");
        return line.parse(static_cast<int>(argv.size()), argv.data(), visible, vm);
    }
}  // namespace

TEST_CASE("CommandLine: one positional argument, required", "[apps]")
{
    std::string file;
    const CommandLine line("program", "Usage: program FILE", "FILE", file);
    po::variables_map vm;
    CHECK(parse(line, {"a.yaml", "--flag", "3"}, vm) == -1);
    CHECK(file == "a.yaml");
    CHECK(vm["flag"].as<int>() == 3);
    po::variables_map none, two, bad, help;
    file.clear();
    CHECK(parse(line, {"--flag", "3"}, none) == 2);
    CHECK(parse(line, {"a.yaml", "b.yaml"}, two) == 2);  // one only
    CHECK(parse(line, {"a.yaml", "--flag", "x"}, bad) == 2);
    CHECK(parse(line, {"--help"}, help) == 0);
}

TEST_CASE("CommandLine: several positional arguments, in order, at least the minimum", "[apps]")
{
    std::vector<std::string> files;
    const CommandLine line("program", "Usage: program FILE...", "FILE", files, 2);
    po::variables_map vm;
    CHECK(parse(line, {"a.yaml", "--flag", "1", "b.yaml", "c.yaml"}, vm) == -1);
    CHECK(files == std::vector<std::string>{"a.yaml", "b.yaml", "c.yaml"});
    files.clear();
    po::variables_map one;
    CHECK(parse(line, {"a.yaml"}, one) == 2);
}

TEST_CASE("CommandLine::run maps bad input to 2 and other failures to 1", "[apps]")
{
    CHECK(CommandLine::run("program", [] { return 0; }) == 0);
    CHECK(CommandLine::run("program", [] { return 130; }) == 130);
    CHECK(CommandLine::run(
              "program", []() -> int { throw ompl_formation::ScenarioError("f.yaml", 3, "k", "bad"); }) == 2);
    CHECK(CommandLine::run("program", []() -> int { throw std::invalid_argument("bad"); }) == 2);
    CHECK(CommandLine::run("program", []() -> int { throw po::invalid_option_value("x"); }) == 2);
    CHECK(CommandLine::run("program", []() -> int { throw std::runtime_error("disk full"); }) == 1);
}
