// Iteration counts of planners that publish none, from the samples they draw (CountingStateSampler,
// CountingGoalState): on a problem no planner can solve, RRT polls its termination condition once per
// iteration, so a condition that trips at its n-th poll leaves exactly n - 1 iterations to count.
#include "ompl_formation/planners/CountingStateSampler.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <catch2/catch.hpp>

namespace ob = ompl::base;
using namespace ompl_formation;

TEST_CASE("RRT's iterations are its uniform and goal samples, whatever its goal bias", "[planners]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const double bias : {0.0, 0.05, 0.5, 1.0})
    {
        INFO("goal bias " << bias);
        auto setup =
            ProblemFile::load(std::string(FORMATION_SOURCE_DIR) + "/tests/apps/data/walled_plane.yaml")
                .makeSetup();
        const CountingStateSampler::Counts counts = CountingStateSampler::install(*setup);
        auto rrt = std::make_shared<ompl::geometric::RRT>(setup->getSpaceInformation());
        rrt->setGoalBias(bias);
        setup->setPlanner(rrt);
        setup->setup();
        counts.reset();
        constexpr unsigned long polls = 500;
        unsigned long seen = 0;
        setup->solve(ob::PlannerTerminationCondition([&] { return ++seen >= polls; }));
        REQUIRE(seen == polls);
        CHECK(CountingStateSampler::iterationsOf("rrt", counts) == polls - 1);
        if (bias == 0.0)
            CHECK(counts.goal->load() == 0);
        if (bias == 1.0)
            CHECK(counts.uniform->load() == 0);
    }
}

TEST_CASE("which planners' samples tell their iterations", "[planners]")
{
    CountingStateSampler::Counts counts{std::make_shared<std::atomic<unsigned long>>(7),
                                        std::make_shared<std::atomic<unsigned long>>(3)};
    CHECK(CountingStateSampler::iterationsOf("rrtconnect", counts) == 7);  // goal samples fill its goal tree
    CHECK(CountingStateSampler::iterationsOf("bitrrt", counts) == 7);
    CHECK(CountingStateSampler::iterationsOf("rrtstar", counts) == 10);
    CHECK_FALSE(CountingStateSampler::iterationsOf("prm", counts).has_value());
    counts.reset();
    CHECK(counts.uniform->load() + counts.goal->load() == 0);
}
