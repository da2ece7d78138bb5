// PathSmoothing: a verified plan to a verified trajectory, with the smoother of a registry or none.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/PathSmoothing.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace ompl_formation;
using Catch::Matchers::Contains;

namespace
{
    std::string summary(const PathSmoothing &smoothing)
    {
        std::ostringstream out;
        JsonWriter json(out);
        json.beginObject();
        smoothing.summarize(json);
        json.endObject();
        return out.str();
    }

    /** The trajectory TimeParameterization makes of \a path as the scenario of \a setup says. */
    Trajectory parameterized(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                             bool onPath)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        tp.setProfile(TimeParameterization::profileFor(CostType::L1));
        return onPath ? tp.computeOnPath(path) : tp.compute(path);
    }
}  // namespace

TEST_CASE("PathSmoothing without a smoother: the plan itself on its direct motions, verified", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const auto path = smoothing_test::simpleManeuverPath(setup);
    REQUIRE(setup.verifyPath(path).valid);
    PathSmoothing::Options options;
    options.smoother = PathSmoothing::none;
    PathSmoothing smoothing(setup, options);
    std::vector<std::string> lines;
    smoothing.setLog([&lines](const std::string &line) { lines.push_back(line); });
    CHECK_THAT(summary(smoothing), Contains("\"smoother\": \"none\"") && Contains("\"dynamics\": null") &&
                                       Contains("\"cost_after\": null"));

    const SmoothingResult r = smoothing.smooth(path);
    const Trajectory expected = parameterized(setup, path, true);
    CHECK(r.trajectory.numSteps() == expected.numSteps());
    CHECK(r.trajectory.timeStep() == expected.timeStep());
    CHECK(r.outcome == SmoothingOutcome::NotRun);
    CHECK(r.status == "none");
    CHECK(r.costBefore == r.costAfter);
    // Rest at every waypoint of a valid plan: the plan is flown exactly and passes the check.
    CHECK(r.feasible);
    CHECK_FALSE(smoothing.usedDecomposition());
    REQUIRE_FALSE(lines.empty());
    CHECK_THAT(lines.front(), Contains("on its direct motions") && Contains("zoh dynamics"));
    CHECK_THAT(summary(smoothing),
               Contains("\"decomposition\": null") && Contains("\"dynamics\": \"zoh\"") &&
                   Contains("\"trajectory_feasible\": true") &&
                   Contains(std::string("\"smoother_outcome\": \"") + toString(SmoothingOutcome::NotRun)));
}

TEST_CASE("PathSmoothing runs the registry's smoother from the whole path's parameterization", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const auto path = smoothing_test::simpleManeuverPath(setup);
    SmootherRegistry registry;
    bool owned = false;
    registry.add("unchanged", "hands back its input",
                 [&owned](const FormationSetup &s, bool ownsProcess)
                 {
                     owned = ownsProcess;
                     return std::make_unique<smoothing_test::Unchanged>(s);
                 });
    PathSmoothing::Options options;
    options.smoother = "unchanged";
    options.cost = CostType::Quadratic;
    options.ownsProcess = true;
    PathSmoothing smoothing(setup, options, registry);
    std::vector<std::string> lines;
    smoothing.setLog([&lines](const std::string &line) { lines.push_back(line); });
    const SmoothingResult r = smoothing.smooth(path);
    CHECK(owned);
    // Not the on-path parameterization: one rest to rest over the whole path.
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(setup.getScenario());
    tp.setProfile(TimeParameterization::profileFor(CostType::Quadratic));
    CHECK(r.trajectory.numSteps() == tp.compute(path).numSteps());
    CHECK(r.cost == CostType::Quadratic);
    CHECK(r.status == "unchanged");
    CHECK(r.feasible);
    REQUIRE(smoothing.usedDecomposition());
    CHECK(*smoothing.usedDecomposition() == Decomposition::Joint);
    CHECK(std::find(lines.begin(), lines.end(), "smoothing with unchanged (quadratic cost)") != lines.end());
    CHECK_THAT(summary(smoothing), Contains("\"smoother\": \"unchanged\"") &&
                                       Contains("\"cost\": \"quadratic\"") &&
                                       Contains("\"decomposition\": \"joint\""));
}

TEST_CASE("PathSmoothing: an explicit decomposition reaches the smoother", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    PathSmoothing::Options options;
    options.smoother = "ipopt";
    options.decomposition = Decomposition::PerSpacecraft;
    PathSmoothing smoothing(setup, options);
    smoothing.smooth(smoothing_test::simpleManeuverPath(setup));
    REQUIRE(smoothing.usedDecomposition());
    CHECK(*smoothing.usedDecomposition() == Decomposition::PerSpacecraft);
    CHECK_THAT(summary(smoothing), Contains("\"decomposition\": \"spacecraft\""));
}

TEST_CASE("PathSmoothing refuses a smoother its registry does not hold", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    PathSmoothing::Options options;
    options.smoother = "sqp";
    CHECK_THROWS_WITH(PathSmoothing(setup, options),
                      "unknown smoother 'sqp': expected one of ipopt, scp, slp, none, auto");
    options.smoother = "ipopt";
    CHECK_THROWS_WITH(PathSmoothing(setup, options, SmootherRegistry()),
                      "unknown smoother 'ipopt': expected one of none, auto");
}

TEST_CASE("PathSmoothing: auto is scp under zoh, ipopt under euler or with a decomposition", "[smoothing]")
{
    PathSmoothing::Options options;
    REQUIRE(options.smoother == PathSmoothing::automatic);
    CHECK(PathSmoothing(FormationSetup(smoothing_test::scenario("simple_maneuver")), options).getSmoother() ==
          "scp");
    CHECK(PathSmoothing(FormationSetup(smoothing_test::scenario("crossing_16")), options).getSmoother() ==
          "scp");
    CHECK(PathSmoothing(FormationSetup(smoothing_test::scenario("crossing_16", Scenario::Dynamics::Euler)),
                        options)
              .getSmoother() == "ipopt");
    options.decomposition = Decomposition::PerSpacecraft;
    CHECK(PathSmoothing(FormationSetup(smoothing_test::scenario("crossing_16")), options).getSmoother() ==
          "ipopt");
}
