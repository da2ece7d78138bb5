// The screens of FormationConstraintModel (issue 19): a pair left out provably cannot reach its
// radius within the step or the motion, one just inside is kept, and on small problems the screened
// answers are those of the full evaluation (the ConstraintModel defaults) exactly.
#include "ompl_formation/spaces/AbsolutePointingConstraint.h"
#include "ompl_formation/spaces/CollisionConstraint.h"
#include "ompl_formation/spaces/FormationConstraintModel.h"
#include "ompl_formation/spaces/RelativePointingConstraint.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
using namespace ompl_formation;

namespace
{
    const double radius = 2.0, safety = 0.02, safeRadius = radius * (1.0 + safety);

    std::shared_ptr<FormationStateSpace> space(unsigned int n)
    {
        ob::RealVectorBounds bounds(3);
        bounds.setLow(-100);
        bounds.setHigh(100);
        return std::make_shared<FormationStateSpace>(n, bounds);
    }

    /** Every pair collision-constrained, a relative cone on each spacecraft and an absolute one on
        every third: the mix of the scenario files. */
    FormationConstraintModel mixedModel(const std::shared_ptr<FormationStateSpace> &s)
    {
        const unsigned int n = s->getNumSpacecraft();
        std::vector<FormationConstraintPtr> c;
        for (unsigned int i = 0; i < n; ++i)
        {
            c.push_back(std::make_shared<RelativePointingConstraint>(
                i, (i + 1) % n, Eigen::Vector3d::UnitX(), 1.2, ConeSense::StayInside, safety, "cone"));
            if (i % 3 == 0)
                c.push_back(std::make_shared<AbsolutePointingConstraint>(
                    i, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0.4, 0.2), 0.5, ConeSense::StayOutside,
                    safety, "sun"));
            for (unsigned int j = i + 1; j < n; ++j)
                c.push_back(std::make_shared<CollisionConstraint>(i, j, radius, safety, "pair"));
        }
        return FormationConstraintModel(s, c);
    }

    void place(const FormationStateSpace &s, ob::State *state, const std::vector<Eigen::Vector3d> &positions)
    {
        for (unsigned int i = 0; i < positions.size(); ++i)
        {
            s.setPosition(state, i, positions[i]);
            s.setAttitude(state, i, Eigen::Quaterniond::Identity());
        }
    }

    /** A step box of half-width \a b on every length coordinate and \a a on every angle. */
    Eigen::VectorXd stepBox(unsigned int n, double b, double a)
    {
        Eigen::VectorXd box(6 * n);
        for (unsigned int c = 0; c < 6 * n; ++c)
            box[c] = c % 6 < 3 ? b : a;
        return box;
    }

    std::vector<std::size_t> indices(const std::vector<NearConstraint> &near)
    {
        std::vector<std::size_t> out;
        for (const auto &e : near)
            out.push_back(e.index);
        return out;
    }
}  // namespace

TEST_CASE("a pair just outside the step screen cannot collide within the step; just inside is kept",
          "[screening]")
{
    // Two spacecraft, one collision constraint. Within a box of half-width b on each position
    // coordinate a spacecraft moves by at most t = sqrt(3) b, so the distance changes by at most 2 t:
    // a pair at d >= R (1 + s) + 2 t + reach keeps margin >= reach for every step in the box.
    const auto s = space(2);
    const FormationConstraintModel model(
        s, {std::make_shared<CollisionConstraint>(0, 1, radius, safety, "a-b")});
    const double b = 0.5, t = std::sqrt(3.0) * b, reach = 1e-6;
    const double screen = safeRadius + 2.0 * t + reach;
    ob::ScopedState<> x(s);
    std::vector<NearConstraint> near;
    for (const double offset : {-1e-6, 1e-6})
    {
        const double d = screen + offset;
        place(*s, x.get(), {Eigen::Vector3d::Zero(), Eigen::Vector3d(d, 0, 0)});
        model.nearConstraints(x.get(), stepBox(2, b, 0.15), reach, ConstraintLimit::Safe, near);
        INFO("distance " << d);
        if (offset < 0)
        {
            REQUIRE(near.size() == 1u);
            CHECK(near[0].margin == Approx(d - safeRadius).epsilon(1e-12));
            CHECK(near[0].bound == Approx(2.0 * t).epsilon(1e-12));
        }
        else
        {
            CHECK(near.empty());
            // The worst step in the box, straight at each other along the diagonal of the box.
            const Eigen::Vector3d corner = Eigen::Vector3d::Constant(b);
            const Eigen::Vector3d ri = corner, rj = Eigen::Vector3d(d, 0, 0) - corner;
            CHECK((ri - rj).norm() - safeRadius >= reach);
            // Even the bound of the L-infinity ball is respected: the box moves each coordinate by b.
            CHECK(d - 2.0 * b - safeRadius > reach);
        }
    }
}

TEST_CASE("a pair just outside the motion screen cannot collide on the motion; just inside is kept",
          "[screening]")
{
    // Spacecraft 0 passes spacecraft 1 (at rest) on a straight line at closest distance dmin.
    // motionConstraints(reach) leaves the pair out only if dmin - R (1 + s) >= reach.
    const auto s = space(2);
    const FormationConstraintModel model(
        s, {std::make_shared<CollisionConstraint>(0, 1, radius, safety, "a-b")});
    const double reach = 0.04;
    ob::ScopedState<> from(s), to(s), mid(s);
    std::vector<std::size_t> kept;
    for (const double offset : {-1e-6, 1e-6})
    {
        const double dmin = safeRadius + reach + offset;
        place(*s, from.get(), {Eigen::Vector3d(-10, dmin, 0), Eigen::Vector3d::Zero()});
        place(*s, to.get(), {Eigen::Vector3d(10, dmin, 0), Eigen::Vector3d::Zero()});
        model.motionConstraints(from.get(), to.get(), reach, ConstraintLimit::True, kept);
        INFO("closest distance " << dmin);
        CHECK(kept.size() == (offset < 0 ? 1u : 0u));
        // Dense sampling: the true margin along the motion never goes below reach when left out.
        double worst = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 2000; ++k)
        {
            s->interpolate(from.get(), to.get(), k / 2000.0, mid.get());
            worst = std::min(worst, model.smallestMargin(mid.get(), ConstraintLimit::True));
        }
        if (offset > 0)
            CHECK(worst >= reach);
        CHECK(worst == Approx(dmin - radius).epsilon(1e-9));
    }
}

TEST_CASE("screened answers equal the full evaluation on random small formations", "[screening]")
{
    ompl::RNG rng(11);
    const unsigned int n = 24;
    const auto s = space(n);
    const FormationConstraintModel model = mixedModel(s);
    const ConstraintModel &base = model;
    ob::ScopedState<> x(s), y(s), mid(s);
    std::vector<NearConstraint> screened, full;
    std::vector<std::size_t> kept;
    Eigen::VectorXd margins(model.numConstraints());
    unsigned int screenedOut = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        // Positions in a box small enough for some pairs to be close, attitudes random.
        const double extent = 4.0 + trial;
        for (unsigned int i = 0; i < n; ++i)
        {
            s->setPosition(x.get(), i,
                           Eigen::Vector3d(rng.uniformReal(-extent, extent), rng.uniformReal(-extent, extent),
                                           rng.uniformReal(-extent, extent)));
            double q[4];
            rng.quaternion(q);
            s->setAttitude(x.get(), i, Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
            s->setPosition(
                y.get(), i,
                s->getPosition(x.get(), i) +
                    Eigen::Vector3d(rng.uniformReal(-2, 2), rng.uniformReal(-2, 2), rng.uniformReal(-2, 2)));
            s->setAttitude(y.get(), i, s->getAttitude(x.get(), i));
        }
        INFO("trial " << trial);
        const Eigen::VectorXd box = stepBox(n, 0.1 + 0.05 * (trial % 10), 0.15);
        for (const auto limit : {ConstraintLimit::Safe, ConstraintLimit::True})
        {
            const double reach = trial % 2 ? 1e-6 : 0.3;
            model.nearConstraints(x.get(), box, reach, limit, screened);
            base.ConstraintModel::nearConstraints(x.get(), box, reach, limit, full);
            REQUIRE(indices(screened) == indices(full));
            for (std::size_t r = 0; r < full.size(); ++r)
            {
                CHECK(screened[r].margin == full[r].margin);
                CHECK(screened[r].bound == full[r].bound);
            }
            std::size_t which = 0, fullWhich = 0;
            const double smallest = model.smallestMargin(x.get(), limit, &which);
            CHECK(smallest == base.ConstraintModel::smallestMargin(x.get(), limit, &fullWhich));
            CHECK(which == fullWhich);
        }
        // The motion screen keeps every constraint that dense sampling sees below the reach.
        const double reach = 0.05;
        model.motionConstraints(x.get(), y.get(), reach, ConstraintLimit::True, kept);
        std::vector<bool> isKept(model.numConstraints(), false);
        for (const std::size_t k : kept)
            isKept[k] = true;
        for (int k = 0; k <= 200; ++k)
        {
            s->interpolate(x.get(), y.get(), k / 200.0, mid.get());
            model.margins(mid.get(), ConstraintLimit::True, margins);
            for (std::size_t c = 0; c < model.numConstraints(); ++c)
                if (margins[c] < reach && !isKept[c])
                    FAIL("constraint " << c << " left out with margin " << margins[c]
                                       << " at t = " << k / 200.0);
        }
        screenedOut += static_cast<unsigned int>(model.numConstraints() - kept.size());
    }
    CHECK(screenedOut > 0u);  // the screen does leave pairs out
}

TEST_CASE("only constraints with a finite screening distance are screened by pair", "[screening]")
{
    const auto s = space(6);
    const FormationConstraintModel model = mixedModel(s);
    // 6 relative cones and 2 absolute ones are evaluated always; the 15 collisions by pair.
    CHECK(model.getUnscreened().size() == 8u);
    CHECK(model.numConstraints() == 8u + 15u);
    for (const std::size_t k : model.getUnscreened())
        CHECK(std::isinf(model.getConstraint(k).screeningDistance()));
}

TEST_CASE(
    "screens that reuse a step's kept pairs answer as the full evaluation, inside and outside "
    "its covers",
    "[screening]")
{
    // A connector step's pattern on a crowd of 40 spacecraft: nearConstraints() at x keeps the close
    // pairs of its boxes grown by each translation; smallestMargin() and motionConstraints() at
    // states within the box (kept pairs), within twice the box (still inside) and far outside (their
    // own grid) must all give the full evaluation's answers, and the next nearConstraints() too.
    ompl::RNG rng(5);
    const unsigned int n = 40;
    const auto s = space(n);
    const FormationConstraintModel model = mixedModel(s);
    const ConstraintModel &base = model;
    ob::ScopedState<> x(s), y(s);
    std::vector<NearConstraint> screened, full;
    std::vector<std::size_t> kept, fullKept;
    const double step = 0.4;
    const Eigen::VectorXd box = stepBox(n, step, 0.15);
    for (unsigned int i = 0; i < n; ++i)
    {
        s->setPosition(
            x.get(), i,
            Eigen::Vector3d(rng.uniformReal(-6, 6), rng.uniformReal(-6, 6), rng.uniformReal(-6, 6)));
        s->setAttitude(x.get(), i, Eigen::Quaterniond::Identity());
    }
    for (int trial = 0; trial < 30; ++trial)
    {
        INFO("trial " << trial);
        model.nearConstraints(x.get(), box, 1e-6, ConstraintLimit::Safe, screened);
        base.ConstraintModel::nearConstraints(x.get(), box, 1e-6, ConstraintLimit::Safe, full);
        REQUIRE(indices(screened) == indices(full));
        // Moves of up to 0.5, 1 and 8 step boxes per coordinate (the last leaves every cover).
        const double move = step * (trial % 3 == 0 ? 0.5 : trial % 3 == 1 ? 1.0 : 8.0);
        for (unsigned int i = 0; i < n; ++i)
        {
            s->setPosition(y.get(), i,
                           s->getPosition(x.get(), i) + Eigen::Vector3d(rng.uniformReal(-move, move),
                                                                        rng.uniformReal(-move, move),
                                                                        rng.uniformReal(-move, move)));
            double q[4];
            rng.quaternion(q);
            s->setAttitude(y.get(), i, Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
        }
        for (const auto limit : {ConstraintLimit::Safe, ConstraintLimit::True})
        {
            std::size_t which = 0, fullWhich = 0;
            CHECK(model.smallestMargin(y.get(), limit, &which) ==
                  base.ConstraintModel::smallestMargin(y.get(), limit, &fullWhich));
            CHECK(which == fullWhich);
        }
        // The motion screen: the same constraints as a fresh model's own grid (the exact smallest
        // distance of the straight lines decides in both).
        for (const double reach : {1e-6, 0.3})
        {
            model.motionConstraints(x.get(), y.get(), reach, ConstraintLimit::True, kept);
            const FormationConstraintModel fresh = mixedModel(s);
            fresh.motionConstraints(x.get(), y.get(), reach, ConstraintLimit::True, fullKept);
            CHECK(kept == fullKept);
        }
        // The next step starts at y for the small moves (inside the covers), stays at x otherwise.
        if (trial % 3 != 2)
            s->copyState(x.get(), y.get());
    }
}
