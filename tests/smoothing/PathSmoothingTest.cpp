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

TEST_CASE(
    "PathSmoothing: when neither the smoother's answer nor its start passes, the plan on its direct "
    "motions is returned",
    "[smoothing]")
{
    // sc1 rounds the resting sc2 on two legs 1.03 from it (R 1, safety margin 0.02: a true margin of
    // 0.01 on the legs), turning at (-1.03, 1.03). The whole path's profile over 8 steps of 1 s cuts that
    // corner: its motion passes about 0.17 inside the safe distance (certified and sampled alike). The plan
    // flown on its direct motions, at rest at the corner, keeps the legs' margin.
    const std::string yaml =
        "name: corner\n"
        "description: a corner around a resting spacecraft\n"
        "seed_reference: none\n"
        "workspace: {lower: [-10, -10, -10], upper: [10, 10, 10]}\n"
        "collision_radius: 1\n"
        "safety_margin: 0.02\n"
        "inertia: [1, 1, 1]\n"
        "spacecraft:\n"
        "  - name: sc1\n"
        "    start: {position: [-1.03, -5.2, 0], attitude: {axis: [0, 0, 1], angle_deg: 0}}\n"
        "    goal: {position: [5.2, 1.03, 0], attitude: {axis: [0, 0, 1], angle_deg: 0}}\n"
        "  - name: sc2\n"
        "    start: {position: [0, 0, 0], attitude: {axis: [0, 0, 1], angle_deg: 0}}\n"
        "    goal: {position: [0, 0, 0], attitude: {axis: [0, 0, 1], angle_deg: 0}}\n"
        "smoother: {total_time: 8, time_step: 1.0}\n";
    const FormationSetup setup(ScenarioLoader::parse(yaml, "corner.yaml"));
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    const auto path = smoothing_test::path(
        setup, {{{Eigen::Vector3d(-1.03, 1.03, 0.0), identity}, {Eigen::Vector3d::Zero(), identity}}});
    REQUIRE(setup.verifyPath(path).valid);
    const TrajectoryVerification start = TrajectoryVerifier(setup).verify(parameterized(setup, path, false));
    REQUIRE(start.minMarginCertified < -0.1);
    REQUIRE(start.minMarginFine < -0.1);  // a true violation, not a loose bound

    SmootherRegistry registry;
    registry.add("unchanged", "hands back its input",
                 [](const FormationSetup &s, bool)
                 { return std::make_unique<smoothing_test::Unchanged>(s); });
    PathSmoothing::Options options;
    options.smoother = "unchanged";
    PathSmoothing smoothing(setup, options, registry);
    const SmoothingResult r = smoothing.smooth(path);
    const Trajectory plan = parameterized(setup, path, true);
    CHECK(r.feasible);
    CHECK(r.trajectory.numSteps() == plan.numSteps());
    CHECK(r.trajectory.numSteps() != parameterized(setup, path, false).numSteps());
    CHECK(r.verification.minMarginCertified >= 0.0);
    CHECK(r.verification.minMarginCertified <= 0.01 + 1e-12);  // a lower bound of the legs' 1.03 - 1.02
    CHECK(r.costAfter == Approx(SmoothingCost::evaluate(plan, CostType::L1)));
    CHECK_THAT(r.fallback, Contains("neither the optimized nor the initial trajectory passes") &&
                               Contains("the plan on its direct motions"));
    CHECK_THAT(summary(smoothing), Contains("\"trajectory_feasible\": true"));
}
