// Parsing of benchmark configs: what each section accepts and that every error names FILE:LINE.
#include "benchmark/BenchmarkConfig.h"
#include "ompl_formation/common/ScenarioError.h"

#include <catch2/catch.hpp>

#include <filesystem>

using ompl_formation::ScenarioError;
using ompl_formation::apps::BenchmarkConfig;

namespace
{
    /** The message of the error that parsing \a text as "dir/x.cfg" raises ("" if none). */
    std::string errorOf(const std::string &text)
    {
        try
        {
            BenchmarkConfig::parse(text, "dir/x.cfg");
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        return "";
    }

    const std::string head = "[problem]\nscenario = s.yaml\n[planner]\nconnectorrrt=\n";
}  // namespace

TEST_CASE("a config gives its problem, limits and planner instances")
{
    const auto c = BenchmarkConfig::parse(
        "# comment\n[problem]\nscenario = ../s.yaml\nname = exp\n"
        "[benchmark]\ntime_limit = 2.5\nmem_limit=100\nrun_count = 7\n"
        "seed = 11\nsave_paths = shortest\n"
        "[planner]\ndirect = connectorrrt\ndirect.connector = direct\n"
        "; another comment\nrrtconnect=\nrrtconnect.range = 0.5\n",
        "dir/x.cfg");
    CHECK(c.scenario == "s.yaml");
    CHECK(c.name == "exp");
    CHECK(c.output == "exp.log");
    CHECK(c.timeLimit == 2.5);
    CHECK(c.memLimit == 100.0);
    CHECK(c.runCount == 7);
    CHECK(c.seed == 11);
    CHECK(c.savePaths == "shortest");
    REQUIRE(c.planners.size() == 2);
    CHECK(c.planners[0].name == "direct");
    CHECK(c.planners[0].type == "connectorrrt");
    CHECK(c.planners[0].params.at("connector") == "direct");
    CHECK(c.planners[0].paramLines.at("connector") == 13);
    CHECK(c.planners[1].type == "rrtconnect");
    CHECK(c.planners[1].params.at("range") == "0.5");
}

TEST_CASE("the experiment is named after the config file by default")
{
    const auto c = BenchmarkConfig::parse(head, "dir/table.cfg");
    CHECK(c.name == "table");
    CHECK(c.output == "table.log");
    CHECK(c.scenario == "dir/s.yaml");
}

TEST_CASE("errors name the file and the line")
{
    CHECK_THAT(errorOf(head + "[benchmark]\ntime_limt = 3\n"),
               Catch::StartsWith("dir/x.cfg:6: field 'benchmark.time_limt': unknown key"));
    CHECK_THAT(errorOf("[problem]\nscenario s.yaml\n"),
               Catch::StartsWith("dir/x.cfg:2:") && Catch::Contains("expected 'key = value'"));
    CHECK_THAT(errorOf(head + "rrtt=\n"),
               Catch::StartsWith("dir/x.cfg:5: field 'planner.rrtt': unknown planner 'rrtt'") &&
                   Catch::Contains("rrtconnect"));
    CHECK_THAT(errorOf(head + "[plan]\n"),
               Catch::StartsWith("dir/x.cfg:5:") && Catch::Contains("unknown section"));
    CHECK_THAT(errorOf(head + "rrt.range = 1\n"),
               Catch::StartsWith("dir/x.cfg:5:") && Catch::Contains("undeclared planner instance 'rrt'"));
    CHECK_THAT(errorOf(head + "connectorrrt=\n"),
               Catch::StartsWith("dir/x.cfg:5:") && Catch::Contains("line 4"));
    CHECK_THAT(errorOf(head + "[benchmark]\nrun_count = -3\n"),
               Catch::StartsWith("dir/x.cfg:6:") && Catch::Contains("integer"));
    CHECK_THAT(errorOf(head + "[benchmark]\ntime_limit = 1s\n"),
               Catch::StartsWith("dir/x.cfg:6:") && Catch::Contains("positive number"));
    CHECK_THAT(errorOf("scenario = s.yaml\n"),
               Catch::StartsWith("dir/x.cfg:1:") && Catch::Contains("outside"));
    CHECK_THAT(errorOf("[planner]\nrrt=\n"), Catch::Contains("problem.scenario"));
    CHECK_THAT(errorOf("[problem]\nscenario = s.yaml\n"), Catch::Contains("no planner"));
}

TEST_CASE("every shipped config parses and names an existing scenario")
{
    int count = 0;
    for (const auto &entry : std::filesystem::directory_iterator(FORMATION_SOURCE_DIR "/benchmarks/configs"))
    {
        if (entry.path().extension() != ".cfg")
            continue;
        INFO(entry.path());
        const auto c = BenchmarkConfig::load(entry.path().string());
        CHECK(std::filesystem::exists(c.scenario));
        CHECK(!c.planners.empty());
        ++count;
    }
    CHECK(count >= 3);
}
