// The certified motion validator against OMPL's DiscreteMotionValidator and dense sampling.
#include "ompl_formation/spaces/AbsolutePointingConstraint.h"
#include "ompl_formation/spaces/CollisionConstraint.h"
#include "ompl_formation/spaces/FormationConstraintModel.h"
#include "ompl_formation/spaces/FormationMotionValidator.h"
#include "ompl_formation/spaces/FormationValidityChecker.h"
#include "ompl_formation/spaces/RelativePointingConstraint.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace ob = ompl::base;
using namespace ompl_formation;

namespace
{
    const double deg = M_PI / 180.0;

    struct Problem
    {
        std::shared_ptr<FormationStateSpace> space;
        std::shared_ptr<FormationConstraintModel> model;
        ob::SpaceInformationPtr si;
    };

    Problem makeProblem(unsigned int n, std::vector<FormationConstraintPtr> constraints)
    {
        ob::RealVectorBounds bounds(3);
        bounds.setLow(-10);
        bounds.setHigh(10);
        Problem p;
        p.space = std::make_shared<FormationStateSpace>(n, bounds);
        p.model = std::make_shared<FormationConstraintModel>(p.space, std::move(constraints));
        p.si = std::make_shared<ob::SpaceInformation>(p.space);
        p.si->setStateValidityChecker(std::make_shared<FormationValidityChecker>(p.si, p.model));
        p.si->setup();
        return p;
    }

    /** Smallest true margin over \a samples evenly spaced points of the direct motion a -> b. */
    double denseMinimum(const Problem &p, const ob::State *a, const ob::State *b, int samples)
    {
        ob::ScopedState<> s(p.space);
        Eigen::VectorXd m(p.model->numConstraints());
        double worst = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= samples; ++k)
        {
            p.space->interpolate(a, b, double(k) / samples, s.get());
            p.model->margins(s.get(), ConstraintLimit::True, m);
            worst = std::min(worst, m.minCoeff());
        }
        return worst;
    }
}  // namespace

TEST_CASE("a thin sun cone between OMPL's samples is caught", "[motion]")
{
    // One spacecraft turns 170 deg about z; its body X axis sweeps the x-y plane. A 0.5 deg sun cone
    // placed midway between two of DiscreteMotionValidator's samples is invisible to it.
    auto placeholder = makeProblem(1, {});
    ob::ScopedState<> a(placeholder.space), b(placeholder.space);
    placeholder.space->setPosition(a.get(), 0, Eigen::Vector3d::Zero());
    placeholder.space->setAttitude(a.get(), 0, Eigen::Quaterniond::Identity());
    placeholder.space->setPosition(b.get(), 0, Eigen::Vector3d::Zero());
    placeholder.space->setAttitude(
        b.get(), 0, Eigen::Quaterniond(Eigen::AngleAxisd(170 * deg, Eigen::Vector3d::UnitZ())));
    const unsigned int segments = placeholder.space->validSegmentCount(a.get(), b.get());
    REQUIRE(segments > 10);
    const double azimuth = 170 * deg * (10.5 / segments);
    const Eigen::Vector3d sun(std::cos(azimuth), std::sin(azimuth), 0.0);

    auto p = makeProblem(
        1, {std::make_shared<AbsolutePointingConstraint>(0, Eigen::Vector3d::UnitX(), sun, 0.5 * deg,
                                                         ConeSense::StayOutside, 0.02, "sun")});
    REQUIRE(p.si->isValid(a.get()));
    REQUIRE(p.si->isValid(b.get()));
    REQUIRE(p.space->validSegmentCount(a.get(), b.get()) == segments);

    ob::DiscreteMotionValidator discrete(p.si);
    CHECK(discrete.checkMotion(a.get(), b.get()));          // OMPL's sampled check misses it
    CHECK(denseMinimum(p, a.get(), b.get(), 20000) < 0.0);  // it is really there
    FormationMotionValidator certified(p.si, p.model);
    CHECK_FALSE(certified.checkMotion(a.get(), b.get()));

    std::pair<ob::State *, double> last(p.si->allocState(), -1.0);
    CHECK_FALSE(certified.checkMotion(a.get(), b.get(), last));
    CHECK(last.second >= 0.0);
    CHECK(last.second < 10.5 / segments);
    CHECK(p.si->isValid(last.first));
    p.si->freeState(last.first);

    // Turning the other way round (-170 deg) never meets the cone and is certified.
    p.space->setAttitude(b.get(), 0,
                         Eigen::Quaterniond(Eigen::AngleAxisd(-170 * deg, Eigen::Vector3d::UnitZ())));
    CHECK(certified.checkMotion(a.get(), b.get()));
}

TEST_CASE("certified motions never violate a constraint (random formations)", "[motion]")
{
    ompl::RNG::setSeed(3);
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
    std::vector<FormationConstraintPtr> constraints;
    for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i + 1; j < 3; ++j)
            constraints.push_back(std::make_shared<CollisionConstraint>(i, j, 4.0, 0.02, "pair"));
    const Eigen::Vector3d sun = Eigen::Vector3d(1, 1, 0).normalized();
    constraints.push_back(std::make_shared<AbsolutePointingConstraint>(0, x, sun, 40 * deg,
                                                                       ConeSense::StayOutside, 0.02, "sun"));
    constraints.push_back(
        std::make_shared<RelativePointingConstraint>(1, 2, y, 60 * deg, ConeSense::StayInside, 0.02, "link"));
    constraints.push_back(std::make_shared<RelativePointingConstraint>(
        2, 0, x, 30 * deg, ConeSense::StayOutside, 0.02, "glare"));
    auto p = makeProblem(3, constraints);
    FormationMotionValidator certified(p.si, p.model);
    auto sampler = p.si->allocStateSampler();
    ob::ScopedState<> a(p.space), b(p.space);
    int accepted = 0, rejected = 0;
    for (int trial = 0; trial < 400 && accepted < 40; ++trial)
    {
        do
            sampler->sampleUniform(a.get());
        while (!p.si->isValid(a.get()));
        // Short motions so that many are valid.
        do
        {
            sampler->sampleUniformNear(b.get(), a.get(), 6.0);
            p.space->interpolate(a.get(), b.get(), 0.3, b.get());
        } while (!p.si->isValid(b.get()));
        if (certified.checkMotion(a.get(), b.get()))
        {
            ++accepted;
            CHECK(denseMinimum(p, a.get(), b.get(), 3000) > 0.0);
        }
        else
            ++rejected;
    }
    CHECK(accepted >= 40);
    CHECK(certified.getCheckedStateCount() > 0);
}

TEST_CASE("a motion needing more points than the limit, or checked after termination, is not certified",
          "[motion]")
{
    // One spacecraft turns 170 deg about z with its body vector 45 deg off z, inside a cone about z
    // whose true margin stays 0.003 (in cosine) all the way, just above the safe limit (gap 0.0028):
    // valid, but every certified step is short.
    const double tilt = 45 * deg, half = std::acos(std::cos(tilt) - 0.003);
    auto p = makeProblem(1, {std::make_shared<AbsolutePointingConstraint>(
                                0, Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt)),
                                Eigen::Vector3d::UnitZ(), half, ConeSense::StayInside, 0.005, "cone")});
    ob::ScopedState<> a(p.space), b(p.space);
    p.space->setPosition(a.get(), 0, Eigen::Vector3d::Zero());
    p.space->setPosition(b.get(), 0, Eigen::Vector3d::Zero());
    p.space->setAttitude(a.get(), 0, Eigen::Quaterniond::Identity());
    p.space->setAttitude(b.get(), 0,
                         Eigen::Quaterniond(Eigen::AngleAxisd(170 * deg, Eigen::Vector3d::UnitZ())));
    REQUIRE(p.si->isValid(a.get()));
    REQUIRE(p.si->isValid(b.get()));

    FormationMotionValidator certified(p.si, p.model);
    REQUIRE(certified.checkMotion(a.get(), b.get()));
    const unsigned long points = certified.getCheckedStateCount();
    INFO(points << " points");
    REQUIRE(points > 256);  // enough for the termination condition to be polled

    certified.setMaxChecks(points);
    CHECK(certified.checkMotion(a.get(), b.get()));
    certified.setMaxChecks(points - 1);
    CHECK_FALSE(certified.checkMotion(a.get(), b.get()));
    CHECK_THROWS_AS(certified.setMaxChecks(0), std::invalid_argument);
    certified.setMaxChecks(100000);

    const ob::PlannerTerminationCondition stop = ob::plannerAlwaysTerminatingCondition();
    const ob::PlannerTerminationCondition go = ob::plannerNonTerminatingCondition();
    certified.setTerminationCondition(&stop);
    const unsigned long before = certified.getCheckedStateCount();
    std::pair<ob::State *, double> last(p.si->allocState(), -1.0);
    CHECK_FALSE(certified.checkMotion(a.get(), b.get(), last));
    CHECK(certified.getCheckedStateCount() - before == 255);  // stopped at the first poll
    CHECK(last.second >= 0.0);
    CHECK(p.si->isValid(last.first));
    p.si->freeState(last.first);
    certified.setTerminationCondition(&go);
    CHECK(certified.checkMotion(a.get(), b.get()));
    certified.setTerminationCondition(nullptr);
    CHECK(certified.checkMotion(a.get(), b.get()));
}
