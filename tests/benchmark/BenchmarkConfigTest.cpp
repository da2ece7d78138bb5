// Parsing of benchmark configs: what each section accepts and that every error names FILE:LINE.
#include "benchmark/BenchmarkConfig.h"
#include "ompl_formation/common/ScenarioError.h"

#include "../common/ScenarioErrorOf.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using ompl_formation::ScenarioError;
using ompl_formation::apps::BenchmarkConfig;

namespace
{
    /** The message of the error that parsing \a text as "dir/x.cfg" raises. */
    std::string errorOf(const std::string &text)
    {
        return ompl_formation::test::scenarioErrorOf([&] { BenchmarkConfig::parse(text, "dir/x.cfg"); },
                                                     text);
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
    CHECK(c.output == "dir/exp.log");  // next to the config, as in OMPL.app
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
    CHECK(c.output == "dir/table.log");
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
    CHECK_THAT(errorOf(head + "connectorrrt.range = 1\nconnectorrrt.range = 2\n"),
               Catch::StartsWith("dir/x.cfg:6:") && Catch::Contains("line 5"));
    CHECK_THAT(errorOf(head + "[problem]\nscenario = t.yaml\n"),
               Catch::StartsWith("dir/x.cfg:6:") && Catch::Contains("twice"));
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

TEST_CASE("OMPL.app's format: inline comments, repeated instances, names, problem settings")
{
    const auto c = BenchmarkConfig::parse(
        "[problem]\nscenario = s.yaml   # the file\nname=exp # named\n"
        "objective = max_min_clearance\nsampler=gaussian\n"
        "[benchmark]\ntime_limit = 60        # s per run\noutput = out/logs\n"
        "[planner]\nRRTConnect=\nrrtconnect=\nrrtconnect.range=100\n"
        "rrtconnect=  # again\nrrtconnect.range=200\nrrtconnect.name=long\n"
        "problem.sampler=obstacle_based\nproblem.objective.threshold = 2.5\n"
        "KPIECE1=\nprmstar=\nlazyprmstar=\nlbtrrt=\nfmt=\nspars=\n",
        "dir/x.cfg");
    CHECK(c.name == "exp");
    CHECK(c.scenario == "dir/s.yaml");
    CHECK(c.timeLimit == 60.0);
    CHECK(c.outputDirectory == "dir/out/logs");
    CHECK(c.output == "dir/out/logs/exp.log");
    REQUIRE(c.planners.size() == 9);
    CHECK(c.planners[0].name == "RRTConnect");
    CHECK(c.planners[0].type == "rrtconnect");
    CHECK(c.planners[0].copy == 1);
    CHECK(c.planners[1].copy == 1);
    CHECK(c.planners[1].params.at("range") == "100");
    CHECK(c.planners[1].logName.empty());
    CHECK(c.planners[2].copy == 2);
    CHECK(c.planners[2].params.at("range") == "200");
    CHECK(c.planners[2].logName == "long");
    CHECK(c.planners[2].params.count("name") == 0);
    // [problem] settings for every instance; problem.* lines for the instance declared last.
    CHECK(c.planners[1].sampler == "gaussian");
    CHECK(c.planners[1].objective == "max_min_clearance");
    CHECK_FALSE(c.planners[1].threshold);
    CHECK(c.planners[2].sampler == "obstacle_based");
    CHECK(c.planners[2].threshold == 2.5);
    CHECK(c.planners[3].type == "kpiece");
    CHECK(c.planners[3].sampler == "gaussian");
    for (const char *type : {"prmstar", "lazyprmstar", "lbtrrt", "fmt", "spars"})
        CHECK(
            std::any_of(c.planners.begin(), c.planners.end(), [&](const auto &p) { return p.type == type; }));
}

TEST_CASE("limits and places a config cannot have")
{
    // Issue 18: OMPL's timed termination overflows on an infinite or huge time limit.
    CHECK_THAT(errorOf(head + "[benchmark]\ntime_limit = inf\n"),
               Catch::StartsWith("dir/x.cfg:6: field 'benchmark.time_limit'") &&
                   Catch::Contains("expected a finite positive number of at most 86400, got 'inf'"));
    CHECK_THAT(
        errorOf(head + "[benchmark]\ntime_limit = 1e10\n"),
        Catch::StartsWith("dir/x.cfg:6: field 'benchmark.time_limit'") && Catch::Contains("at most 86400"));
    CHECK_NOTHROW(BenchmarkConfig::parse(head + "[benchmark]\ntime_limit = 86400\n", "dir/x.cfg"));
    CHECK_THAT(errorOf(head + "[benchmark]\noutput = x.log\n"),
               Catch::StartsWith("dir/x.cfg:6: field 'benchmark.output'") && Catch::Contains("directory"));
    CHECK_THAT(errorOf(head + "problem.sampler = magic\n"),
               Catch::StartsWith("dir/x.cfg:5: field 'planner.problem.sampler'"));
    CHECK_THAT(errorOf("[problem]\nscenario = s.yaml\n[planner]\nproblem.sampler = gaussian\nrrt=\n"),
               Catch::StartsWith("dir/x.cfg:4:") && Catch::Contains("before any planner"));
    CHECK_THAT(errorOf(head + "[problem]\nrobot = r.dae\n"),
               Catch::StartsWith("dir/x.cfg:6: field 'problem.robot'") && Catch::Contains("scenario file"));
    CHECK_THAT(errorOf(head + "[problem]\nobjective = mechanical_work\n"),
               Catch::StartsWith("dir/x.cfg:6: field 'problem.objective'"));
    // "sub/" and ".." are directories like any other, resolved against the config's directory.
    CHECK(BenchmarkConfig::parse(head + "[benchmark]\noutput = sub/\n", "dir/x.cfg").output ==
          "dir/sub/x.log");
    CHECK(BenchmarkConfig::parse(head + "[benchmark]\noutput = ..\n", "dir/x.cfg").output == "x.log");
}
