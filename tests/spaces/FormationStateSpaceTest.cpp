// Contract of FormationStateSpace in the style of OMPL's StateSpaceTest, on random states.
#include "ompl_formation/spaces/FormationStateSpace.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace ob = ompl::base;
using ompl_formation::FormationStateSpace;

namespace
{
    std::shared_ptr<FormationStateSpace> makeSpace(unsigned int n)
    {
        ob::RealVectorBounds bounds(3);
        bounds.setLow(-10);
        bounds.setHigh(10);
        auto space = std::make_shared<FormationStateSpace>(n, bounds);
        space->setup();
        return space;
    }
}  // namespace

TEST_CASE("FormationStateSpace passes OMPL's sanity checks", "[spaces]")
{
    ompl::RNG::setSeed(7);
    for (unsigned int n : {1u, 3u, 8u})
    {
        auto space = makeSpace(n);
        REQUIRE_NOTHROW(space->sanityChecks());
        CHECK(space->getDimension() == 6 * n);
        CHECK(space->isLocked());
    }
}

TEST_CASE("distance is the seed's metric", "[spaces]")
{
    auto space = makeSpace(2);
    ob::ScopedState<> a(space), b(space);
    for (unsigned int i = 0; i < 2; ++i)
    {
        space->setPosition(a.get(), i, Eigen::Vector3d::Zero());
        space->setAttitude(a.get(), i, Eigen::Quaterniond::Identity());
    }
    b = a;
    // Spacecraft 0 moves by (3, 4, 0) -> 5; spacecraft 1 turns 90 deg about z -> Ka * pi/2.
    space->setPosition(b.get(), 0, Eigen::Vector3d(3, 4, 0));
    space->setAttitude(b.get(), 1, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
    CHECK(space->distance(a.get(), b.get()) == Approx(5.0 + 6.0 * M_PI / 2));
    space->setOrientationWeight(0.5);
    CHECK(space->distance(a.get(), b.get()) == Approx(5.0 + 0.5 * M_PI / 2));
    // q and -q are one attitude.
    Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
    Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
    CHECK(FormationStateSpace::rotationAngle(q, minusQ) == Approx(0.0).margin(1e-7));
}

TEST_CASE("metric and interpolation contract on random states", "[spaces]")
{
    ompl::RNG::setSeed(11);
    auto space = makeSpace(4);
    auto sampler = space->allocStateSampler();
    ob::ScopedState<> a(space), b(space), c(space), mid(space), copy(space);
    for (int trial = 0; trial < 200; ++trial)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        sampler->sampleUniform(c.get());
        const double ab = space->distance(a.get(), b.get());
        CHECK(space->distance(a.get(), a.get()) == Approx(0.0).margin(1e-6));
        CHECK(ab == Approx(space->distance(b.get(), a.get())));
        CHECK(ab <= space->distance(a.get(), c.get()) + space->distance(c.get(), b.get()) + 1e-9);
        CHECK(ab <= space->getMaximumExtent());

        space->interpolate(a.get(), b.get(), 0.0, mid.get());
        CHECK(space->distance(mid.get(), a.get()) == Approx(0.0).margin(1e-6));
        space->interpolate(a.get(), b.get(), 1.0, mid.get());
        CHECK(space->distance(mid.get(), b.get()) == Approx(0.0).margin(1e-6));
        space->interpolate(a.get(), b.get(), 0.5, mid.get());
        CHECK(space->distance(a.get(), mid.get()) == Approx(ab / 2).epsilon(1e-6));
        CHECK(space->distance(mid.get(), b.get()) == Approx(ab / 2).epsilon(1e-6));

        space->copyState(copy.get(), a.get());
        CHECK(space->equalStates(copy.get(), a.get()));
    }
}

TEST_CASE("interpolate may write into one of its inputs (OMPL's aliasing case)", "[spaces]")
{
    // OMPL's StateSpaceTest calls interpolate(s3, s2, 0.5, s3): the result must be the one computed
    // into a separate state, whether it overwrites the start or the end.
    ompl::RNG::setSeed(13);
    auto space = makeSpace(3);
    auto sampler = space->allocStateSampler();
    ob::ScopedState<> from(space), to(space), expected(space), aliased(space);
    for (int trial = 0; trial < 50; ++trial)
    {
        sampler->sampleUniform(from.get());
        sampler->sampleUniform(to.get());
        for (const double t : {0.0, 0.3, 0.5, 1.0})
        {
            space->interpolate(from.get(), to.get(), t, expected.get());
            space->copyState(aliased.get(), from.get());
            space->interpolate(aliased.get(), to.get(), t, aliased.get());
            CHECK(space->distance(aliased.get(), expected.get()) == Approx(0.0).margin(1e-12));
            space->copyState(aliased.get(), to.get());
            space->interpolate(from.get(), aliased.get(), t, aliased.get());
            CHECK(space->distance(aliased.get(), expected.get()) == Approx(0.0).margin(1e-12));
        }
    }
}

TEST_CASE("typed accessors and default projection", "[spaces]")
{
    auto space = makeSpace(3);
    ob::ScopedState<> s(space);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
    space->setPosition(s.get(), 2, Eigen::Vector3d(1, -2, 3));
    space->setAttitude(s.get(), 2, q);
    CHECK(space->getPosition(s.get(), 2).isApprox(Eigen::Vector3d(1, -2, 3)));
    CHECK(space->getAttitude(s.get(), 2).coeffs().isApprox(q.coeffs()));
    // OMPL stores (x, y, z, w): the seed's [q1 q2 q3 q4] with the scalar last.
    CHECK(space->spacecraft(s.get(), 2).rotation().w == Approx(q.w()));
    CHECK(space->spacecraft(s.get(), 2).rotation().y == Approx(q.y()));

    REQUIRE(space->hasDefaultProjection());
    auto projection = space->getDefaultProjection();
    CHECK(projection->getDimension() == 3);
    for (unsigned int i = 0; i < 3; ++i)
        space->setPosition(s.get(), i, Eigen::Vector3d(i, 0, 0));
    Eigen::VectorXd p(3);
    projection->project(s.get(), p);
    // w_i = cos(pi (i + 1/2) / 3): 0.866, 0, -0.866.
    CHECK(p[0] == Approx(std::cos(M_PI * 2.5 / 3) * 2).margin(1e-12));
}
