// Potential-Extend at swarm scale (issues 18 and 19): the step program sees only the near-active
// constraints, in memory linear in them, and the connector stops on its termination condition.
#include "ompl_formation/planners/PotentialConnector.h"
#include "ompl_formation/spaces/CollisionConstraint.h"
#include "ompl_formation/spaces/FormationConstraintModel.h"
#include "ompl_formation/spaces/FormationMotionValidator.h"
#include "ompl_formation/spaces/FormationValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

namespace ob = ompl::base;
using namespace ompl_formation;

namespace
{
    /** Peak resident memory of this process (kB), from /proc/self/status; 0 where unknown. */
    long peakResidentKb()
    {
        std::ifstream status("/proc/self/status");
        std::string line;
        while (std::getline(status, line))
            if (line.rfind("VmHWM:", 0) == 0)
                return std::stol(line.substr(6));
        return 0;
    }
}  // namespace

TEST_CASE("a problem with 100,000 constraints neither exhausts memory nor overruns its termination condition",
          "[connector]")
{
    // 448 spacecraft on an 8 x 8 x 7 lattice of spacing 2.1, every pair collision-constrained
    // (R = 2, safety 0.02): 100,128 constraints. With a step of 1.5 a pair is near-active up to
    // 2.04 + 2 sqrt(3) 1.5 = 7.2 apart: about 180 neighbours each, some 40,000 rows in the first step
    // program (12.8 GB as the dense m x m matrix it used to be). The goal is the lattice mirrored
    // through its centre: every spacecraft has to pass through the others. The termination
    // condition trips after a count of polls, not a clock.
    const unsigned int nx = 8, ny = 8, nz = 7, n = nx * ny * nz;
    const double spacing = 2.1;
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-40);
    bounds.setHigh(40);
    auto space = std::make_shared<FormationStateSpace>(n, bounds);
    std::vector<FormationConstraintPtr> constraints;
    for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = i + 1; j < n; ++j)
            constraints.push_back(std::make_shared<CollisionConstraint>(i, j, 2.0, 0.02, "pair"));
    REQUIRE(constraints.size() == 100128u);
    auto model = std::make_shared<FormationConstraintModel>(space, std::move(constraints));
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<FormationValidityChecker>(si, model));
    si->setMotionValidator(std::make_shared<FormationMotionValidator>(si, model));
    si->setup();
    ob::ScopedState<> start(space), goal(space);
    const Eigen::Vector3d centre(0.5 * (nx - 1), 0.5 * (ny - 1), 0.5 * (nz - 1));
    unsigned int i = 0;
    for (unsigned int a = 0; a < nx; ++a)
        for (unsigned int b = 0; b < ny; ++b)
            for (unsigned int c = 0; c < nz; ++c, ++i)
            {
                const Eigen::Vector3d r = spacing * (Eigen::Vector3d(a, b, c) - centre);
                space->setPosition(start.get(), i, r);
                space->setPosition(goal.get(), i, -r);
                space->setAttitude(start.get(), i, Eigen::Quaterniond::Identity());
                space->setAttitude(goal.get(), i, Eigen::Quaterniond::Identity());
            }
    REQUIRE(si->isValid(start.get()));
    REQUIRE(si->isValid(goal.get()));

    PotentialConnector connector(si, model);
    connector.setStep(1.5);
    const unsigned int budget = 40;
    unsigned int polls = 0, pollsAfterTrip = 0;
    const ob::PlannerTerminationCondition ptc(
        [&]
        {
            if (++polls > budget)
                ++pollsAfterTrip;
            return polls > budget;
        });
    std::vector<ob::State *> branch;
    const bool reached = connector.connect(start.get(), goal.get(), ptc, branch);
    CHECK_FALSE(reached);
    CHECK(polls > budget);        // it ran until the condition tripped ...
    CHECK(pollsAfterTrip <= 8u);  // ... and stopped within a few polls of it
    CHECK(connector.getStepCount() >= 1u);
    for (std::size_t k = 0; k < branch.size(); ++k)
    {
        CHECK(si->isValid(branch[k]));
        CHECK(si->checkMotion(k == 0 ? start.get() : branch[k - 1], branch[k]));
    }
    for (ob::State *s : branch)
        si->freeState(s);
    // The dense m x m program would be 12.8 GB; the whole test stays below 2 GB.
    const long peak = peakResidentKb();
    INFO("peak resident memory " << peak << " kB");
    CHECK(peak < 2L * 1024 * 1024);
}
