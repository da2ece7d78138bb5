// Every written trajectory is the motion its inputs produce (issue "Trajectories a spacecraft can fly"):
// trajectory.csv re-integrated independently (Reintegration.h: RK4, 100 sub-steps per step, held
// inputs) reaches every written state and the goal at rest within 1e-6; and what is called feasible is
// certified between the points.
//
// Every formation scenario file: the plan flown on its direct motions (what --smoother none writes).
// The smoothed trajectories of the files up to 4 spacecraft and of crossing_8 are re-integrated by
// FeasibilityContractTest, which smooths them anyway.
#include "Reintegration.h"
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"
#include "ompl_formation/smoothing/TrajectoryWriter.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <filesystem>

using namespace ompl_formation;

TEST_CASE("Every formation scenario: the plan on its direct motions is flyable and certified", "[smoothing]")
{
    ompl::RNG::setSeed(5);
    const std::filesystem::path dir = std::filesystem::path(FORMATION_BINARY_DIR) / "flyability";
    std::filesystem::create_directories(dir);
    unsigned int tested = 0;
    for (const std::string &name : smoothing_test::formationScenarios())
    {
        INFO(name);
        const Scenario scenario = smoothing_test::scenario(name);
        REQUIRE(scenario.dynamics == Scenario::Dynamics::Zoh);
        FormationSetup setup(scenario);
        const auto path = smoothing_test::planned(setup, 10.0);
        REQUIRE(path.getStateCount() >= 2);
        REQUIRE(setup.verifyPath(path).valid);
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(scenario);
        const Trajectory plan = tp.computeOnPath(path);
        const TrajectoryVerification v = TrajectoryVerifier(setup).verify(plan);
        // A certified path flown exactly on its direct motions keeps its certificate.
        CHECK(v.minMarginCertified >= 0.0);
        CHECK(v.ok(1e-6));
        TrajectoryWriter(setup).writeCsv((dir / (name + ".csv")).string(), plan);
        const smoothing_test::Reintegration r = smoothing_test::reintegrate(
            (dir / (name + ".csv")).string(), smoothing_test::expectedOf(scenario));
        CHECK(r.points == static_cast<std::size_t>(plan.numSteps()) * plan.numSpacecraft());
        CHECK(r.maxStateError < 1e-6);
        CHECK(r.maxGoalError < 1e-6);
        ++tested;
    }
    CHECK(tested == 23);
}
