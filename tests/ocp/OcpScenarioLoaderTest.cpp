// OcpScenarioLoader on hostile input: what crashed or was silently ignored is an error with file and
// line (issue 18).
#include "ompl_formation/ocp/OcpScenarioLoader.h"

#include "../common/ScenarioErrorOf.h"

#include <catch2/catch.hpp>

#include <string>

using namespace ompl_formation;
using namespace ompl_formation::ocp;
using Catch::Matchers::Contains;

namespace
{
    // One phase through a sensing disc: speed, input, sensing area.
    const std::string valid = R"(name: p
description: x
seed_reference: x
vehicle: {speed_min: 0.9, speed_max: 1.1, input_max: 0.5}
start: {position: [0, 0], velocity: [1, 0]}
goal: {position: [10, 0], velocity: [1, 0]}
phases:
  - name: only
    nodes: 5
    inside_circle: {center: [5, 0], radius: 20}
    guess: {path: [[0, 0], [10, 0]]}
)";

    std::string errorOf(const std::string &text)
    {
        return test::scenarioErrorOf([&] { OcpScenarioLoader::parse(text, "dir/p.yaml"); }, text);
    }
}  // namespace

TEST_CASE("OcpScenarioLoader: the valid base problem loads", "[ocp][hostile]")
{
    const OcpScenario s =
        OcpScenarioLoader::parse(valid + "solver: {initial_margin: {speed: 0.002}}\n", "p.yaml");
    REQUIRE(s.solver.initialMargins.size() == 1);
    CHECK(s.solver.initialMargins[0].second == 0.002);
}

TEST_CASE("OcpScenarioLoader: a non-scalar key is an error, not an escaped yaml-cpp exception",
          "[ocp][hostile]")
{
    CHECK_THAT(errorOf("[]:\n"), Contains("dir/p.yaml:1: expected a plain text key"));
    CHECK_THAT(errorOf(valid + "solver: {ipopt: {[a]: 1}}\n"), Contains("expected a plain text key"));
}

TEST_CASE("OcpScenarioLoader: a directory is refused with a message", "[ocp][hostile]")
{
    CHECK_THROWS_WITH(OcpScenarioLoader::load(FORMATION_SOURCE_DIR "/scenarios"),
                      Contains("expected a file, got a directory"));
    CHECK_THROWS_WITH(OcpScenarioLoader::load("/dev/zero"), Contains("expected a regular file"));
}

TEST_CASE("OcpScenarioLoader: duplicate keys and second documents are errors", "[ocp][hostile]")
{
    CHECK_THAT(errorOf(valid + "name: q\n"),
               Contains("dir/p.yaml:12: field 'name': duplicate key (first given on line 1)"));
    CHECK_THAT(errorOf(valid + "---\n"), Contains("expected one YAML document"));
}

TEST_CASE("OcpScenarioLoader: an unknown initial_margin name is an error with the constraints there are",
          "[ocp][hostile]")
{
    CHECK_THAT(
        errorOf(valid + "solver:\n  initial_margin: {sped: 0.002}\n"),
        Contains("dir/p.yaml:13: field 'solver.initial_margin.sped': no path constraint of that name; this "
                 "problem has: input, sensing area, speed"));
}

TEST_CASE("OcpScenarioLoader: a bad solver.ipopt option is an error with file and line, before any solve",
          "[ocp][hostile]")
{
    CHECK_THAT(errorOf(valid + "solver:\n  ipopt: {no_such_option: 3}\n"),
               Contains("dir/p.yaml:13: field 'solver.ipopt.no_such_option': Ipopt has no option"));
    CHECK_THAT(errorOf(valid + "solver:\n  ipopt: {nlp_scaling_method: sideways}\n"),
               Contains("field 'solver.ipopt.nlp_scaling_method'"));
    const OcpScenario ok =
        OcpScenarioLoader::parse(valid + "solver:\n  ipopt: {acceptable_iter: 5}\n", "p.yaml");
    CHECK(ok.solver.ipoptOptions.size() == 1);
}

TEST_CASE("OcpScenarioLoader: node and sub-sample counts are bounded", "[ocp][hostile]")
{
    // 1e8 nodes passed the loader and took minutes building the guess (found by fuzzing).
    CHECK_THAT(errorOf(valid.substr(0, valid.find("nodes: 5")) + "nodes: 100000000\n" +
                       valid.substr(valid.find("nodes: 5") + 9)),
               Contains("dir/p.yaml:9: field 'phases[0].nodes': expected an integer in [2, 10000]"));
    CHECK_THAT(errorOf(valid + "solver: {check_subsamples: 1001}\n"),
               Contains("field 'solver.check_subsamples': expected an integer in [1, 1000]"));
}
