// IpoptSmoother's ways of splitting the NLP: the seed's per-spacecraft sweeps and the joint NLP in
// trust-region rounds with screened constraints, against the one joint NLP.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace ompl_formation;

namespace
{
    // OMPL's seed must be set before any random number generator exists: before the first test.
    const bool seeded = []
    {
        ompl::RNG::setSeed(11);
        return true;
    }();

    Trajectory initialTrajectory(const FormationSetup &setup, const ompl::geometric::PathGeometric &path)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        tp.setProfile(TimeParameterization::profileFor(CostType::L1));
        return tp.compute(path);
    }

    /** A plan of \a setup's scenario (20 s), time-parameterized. */
    Trajectory plannedTrajectory(FormationSetup &setup)
    {
        const auto path = smoothing_test::planned(setup, 20.0);
        REQUIRE(path.getStateCount() >= 2);
        return initialTrajectory(setup, path);
    }

    SmoothingResult smooth(const FormationSetup &setup, const Trajectory &initial,
                           const std::function<void(IpoptSmoother &)> &configure)
    {
        IpoptSmoother smoother(setup);
        configure(smoother);
        IpoptSmoother::SolverOptions solver = smoother.getSolverOptions();
        solver.timeLimit = ompl_formation::test::scaled(solver.timeLimit);  // converged results are checked
        smoother.setSolverOptions(solver);
        return smoother.smooth(initial);
    }

    void checkSound(const SmoothingResult &r)
    {
        INFO(r.status << ": " << r.fallback);
        CHECK(r.feasible);
        CHECK(r.fallback.empty());
        CHECK(r.minMarginFine >= 0.0);
        CHECK(r.maxDynamicsResidual < 1e-3);
        CHECK(r.costAfter < r.costBefore);
        CHECK(r.costAfter >= r.costLowerBound * (1.0 - 1e-6));
    }

    /** Changes \a s's options of one strategy by \a change (get, change, set). */
    template <typename Change>
    void changeRounds(IpoptSmoother &s, Change change)
    {
        IpoptSmoother::RoundOptions o = s.getRoundOptions();
        change(o);
        s.setRoundOptions(o);
    }
    template <typename Change>
    void changeAutomatic(IpoptSmoother &s, Change change)
    {
        IpoptSmoother::AutomaticOptions o = s.getAutomaticOptions();
        change(o);
        s.setAutomaticOptions(o);
    }
}  // namespace

TEST_CASE(
    "Per-spacecraft sweeps and screened trust-region rounds: feasible, converged, rounds no costlier than "
    "joint, warm-started sweeps cheaper than cold ones",
    "[smoothing]")
{
    REQUIRE(seeded);
    for (const char *name : {"coupled_maneuver", "formation_shape_change"})
    {
        INFO(name);
        FormationSetup setup(smoothing_test::scenario(name));
        const Trajectory initial = plannedTrajectory(setup);

        const SmoothingResult joint = smooth(setup, initial, [](IpoptSmoother &) {});
        checkSound(joint);

        const SmoothingResult sweeps =
            smooth(setup, initial,
                   [](IpoptSmoother &s) { s.setDecomposition(IpoptSmoother::Decomposition::PerSpacecraft); });
        checkSound(sweeps);
        CHECK(sweeps.outcome == SmoothingOutcome::Converged);

        // Rounds end where the box is inactive: a KKT point of the joint NLP, though not necessarily the
        // one joint solve's (on coupled_maneuver the rounds find a cheaper one, 3.27 against 3.41).
        const SmoothingResult rounds = smooth(
            setup, initial, [](IpoptSmoother &s) { changeRounds(s, [](auto &o) { o.trustRegion = 1.0; }); });
        checkSound(rounds);
        CHECK(rounds.outcome == SmoothingOutcome::Converged);
        CHECK(rounds.costAfter <= joint.costAfter * (1.0 + 1e-3));

        // Automatic above the screening limit: joint rounds of lazily added rows, no box. They end at a
        // KKT point of the whole NLP (no left-out row violated), here the one joint solve's.
        const SmoothingResult lazy =
            smooth(setup, initial,
                   [](IpoptSmoother &s) { changeAutomatic(s, [](auto &o) { o.screeningLimit = 1; }); });
        checkSound(lazy);
        CHECK(lazy.status.find("round") != std::string::npos);
        CHECK(lazy.costAfter <= joint.costAfter * (1.0 + 1e-3));

        // Automatic above the joint limit: sweeps whose per-spacecraft NLPs add rows lazily. Each NLP
        // ends at a KKT point of that spacecraft's NLP with every row, so the sweeps reach the cost of
        // the sweeps with every row (not necessarily the same point).
        const auto automaticSweeps = [&](bool warm)
        {
            return smooth(setup, initial,
                          [warm](IpoptSmoother &s)
                          {
                              changeAutomatic(s,
                                              [](auto &o)
                                              {
                                                  o.screeningLimit = 1;
                                                  o.jointLimit = 1;
                                                  o.sweepRowLimit =
                                                      1;  // zoh keeps every row up to 16 by default
                                              });
                              IpoptSmoother::SolverOptions solver = s.getSolverOptions();
                              solver.warmStarts = warm;
                              s.setSolverOptions(solver);
                          });
        };
        const SmoothingResult lazySweeps = automaticSweeps(true);
        checkSound(lazySweeps);
        CHECK(lazySweeps.outcome == SmoothingOutcome::Converged);
        CHECK(lazySweeps.status.find("(lazy rows)") != std::string::npos);
        CHECK(lazySweeps.costAfter <= sweeps.costAfter * (1.0 + 1e-2));

        // They warm-start each spacecraft's NLP from its last multipliers and rows. Without that:
        // measured 244 against 167 and 115 against 73 iterations, same cost (smoother-benchmark
        // --methods sweep --trust-region 1 --lazy-rows [--cold]); misplaced multipliers would need as
        // many iterations as a cold start, or fail and be retried cold.
        const SmoothingResult cold = automaticSweeps(false);
        checkSound(cold);
        CHECK(lazySweeps.iterations < 0.85 * cold.iterations);
        CHECK(std::abs(lazySweeps.costAfter - cold.costAfter) <= 1e-3 * cold.costAfter);
    }
}

TEST_CASE(
    "Trust region: one round moves no position further than the box, and the screened-out constraints "
    "stay met",
    "[smoothing]")
{
    REQUIRE(seeded);
    FormationSetup setup(smoothing_test::scenario("coupled_maneuver"));
    const Trajectory initial = plannedTrajectory(setup);
    constexpr double box = 0.05;
    const SmoothingResult r = smooth(setup, initial,
                                     [](IpoptSmoother &s)
                                     {
                                         changeRounds(s,
                                                      [](auto &o)
                                                      {
                                                          o.trustRegion = box;
                                                          o.maxRounds = 1;
                                                      });
                                     });
    INFO(r.status << ": " << r.fallback);
    CHECK(r.feasible);
    CHECK(r.verification.minMarginCertified >= 0.0);
    CHECK(r.costAfter < r.costBefore);
    double moved = 0.0;
    for (unsigned int k = 2; k < initial.numSteps(); ++k)
        for (unsigned int i = 0; i < initial.numSpacecraft(); ++i)
            moved = std::max(
                moved, (r.trajectory.at(k, i).position - initial.at(k, i).position).cwiseAbs().maxCoeff());
    // The returned states are the propagation of the NLP's inputs (zoh), which meet its defect rows to
    // Ipopt's tolerance: 1e-6 of slack on top of the box.
    CHECK(moved <= box + 1e-6);
    CHECK(moved >= 0.5 * box);  // the box was the binding limit: one round cannot reach the optimum
}

TEST_CASE("Automatic decomposition: joint up to the joint limit (16), per spacecraft above", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("coupled_maneuver"));
    IpoptSmoother smoother(setup);
    using D = IpoptSmoother::Decomposition;
    CHECK(smoother.getDecomposition() == D::Automatic);
    CHECK(smoother.getAutomaticOptions().screeningLimit == 8);
    // The model's joint limit: 16 under Euler, 8 under zoh (its joint NLP is the slower one).
    const auto euler = Scenario::Dynamics::Euler;
    const auto zoh = Scenario::Dynamics::Zoh;
    CHECK(smoother.getAutomaticOptions().jointLimitFor(euler) == 16);
    CHECK(smoother.getAutomaticOptions().jointLimitFor(zoh) == 8);
    CHECK(smoother.decompositionFor(8, euler) == D::Joint);
    CHECK(smoother.decompositionFor(16, euler) == D::Joint);
    CHECK(smoother.decompositionFor(17, euler) == D::PerSpacecraft);
    CHECK(smoother.decompositionFor(8) == D::Joint);
    CHECK(smoother.decompositionFor(9) == D::PerSpacecraft);
    CHECK(smoother.getAutomaticOptions().sweepRowLimitFor(zoh) == 16);
    CHECK(smoother.getAutomaticOptions().sweepRowLimitFor(euler) == 0);
    changeAutomatic(smoother, [](auto &o) { o.jointLimit = 2; });
    CHECK(smoother.decompositionFor(3) == D::PerSpacecraft);
    smoother.setDecomposition(D::Joint);
    CHECK(smoother.decompositionFor(64) == D::Joint);
    smoother.setDecomposition(D::PerSpacecraft);
    CHECK(smoother.decompositionFor(1) == D::PerSpacecraft);
}
