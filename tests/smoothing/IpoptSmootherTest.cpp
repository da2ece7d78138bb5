// The Ipopt smoother on the seed's small examples (sections 2.3.1, 2.3.2, 2.4.2).
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace ompl_formation;

namespace
{
    // OMPL's seed must be set before any random number generator exists: before the first test.
    const bool seeded = []
    {
        ompl::RNG::setSeed(7);
        return true;
    }();

    /** Smooths \a path with \a cost, starting from the profile that is optimal for the other cost. */
    SmoothingResult smooth(FormationSetup &setup, const ompl::geometric::PathGeometric &path, CostType cost,
                           bool otherProfile = false)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        const CostType profileCost =
            otherProfile ? (cost == CostType::L1 ? CostType::Quadratic : CostType::L1) : cost;
        tp.setProfile(TimeParameterization::profileFor(profileCost));
        IpoptSmoother smoother(setup);
        smoother.setCostType(cost);
        return smoother.smooth(tp.compute(path));
    }

    void checkSound(const SmoothingResult &r)
    {
        INFO(r.status << ": " << r.fallback);
        CHECK(r.feasible);
        // A start already at the lower bound (a straight plan, constant speed) may come back as
        // the input: Ipopt ends within its tolerance above it, and the contract keeps the cheaper one.
        CHECK((r.fallback.empty() || r.costBefore <= r.costLowerBound * (1.0 + 1e-4)));
        CHECK(r.minMarginFine >= 0.0);
        CHECK(r.maxDynamicsResidual < 1e-3);
        CHECK(r.verification.maxBoundaryError < 1e-9);
        CHECK(r.costAfter <= r.costBefore * (1.0 + 1e-6));
        CHECK(r.costAfter >= r.costLowerBound * (1.0 - 1e-6));
    }
}  // namespace

TEST_CASE("Example A, quadratic cost: the optimum 12 (|D|^2 + theta^2) / (dt^3 K (K^2 - 1))", "[smoothing]")
{
    // Unconstrained (seed 2.4.2): translation and the 90 deg turn decouple; each is a rest-to-rest
    // double integrator whose discrete optimum has parabolic speed. K = 40, dt = 1, J = I.
    FormationSetup setup(smoothing_test::scenario("example_a"));
    const SmoothingResult r = smooth(setup, smoothing_test::path(setup), CostType::Quadratic, true);
    checkSound(r);
    CHECK(r.outcome == SmoothingOutcome::Converged);
    const double k = 40.0, theta = M_PI / 2.0;
    CHECK(r.costAfter == Approx(12.0 * (1400.0 + theta * theta) / (k * (k * k - 1.0))).epsilon(1e-4));
    CHECK(r.costBefore > 5.0 * r.costAfter);  // constant speed is far from quadratic-optimal
}

TEST_CASE("Example A, L1 cost: reaches the L1 lower bound", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("example_a"));
    const SmoothingResult r = smooth(setup, smoothing_test::path(setup), CostType::L1, true);
    checkSound(r);
    // Held inputs (zoh): one push and one stop of the translation and of the 90 deg turn about z at
    // constant speed attain 2 (|D|_1 + J theta) / ((K-1) dt) (SmoothingCost::lowerBound()).
    const double k = 40.0;
    const double bound = 2.0 * (60.0 + M_PI / 2.0) / (k - 1.0);
    CHECK(r.costLowerBound == Approx(bound).epsilon(1e-12));
    CHECK(r.costAfter == Approx(bound).epsilon(1e-5));
}

TEST_CASE("Simple maneuver (seed 2.3.1): tight against the sun constraint, both costs", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const auto path = smoothing_test::simpleManeuverPath(setup);
    REQUIRE(setup.verifyPath(path).valid);
    for (const CostType cost : {CostType::L1, CostType::Quadratic})
    {
        const SmoothingResult r = smooth(setup, path, cost);
        checkSound(r);
        CHECK(r.costAfter < 0.95 * r.costBefore);
        // Fig. 2.3: "very close" to the constraint. The safe cone is 40.8 deg, so the true margin at
        // the points bottoms out near cos 40 - cos 40.8 = 0.0090.
        const double safeGap = std::cos(40.0 * M_PI / 180.0) - std::cos(40.8 * M_PI / 180.0);
        CHECK(r.minMarginFine == Approx(safeGap).margin(2e-3));
        CHECK(r.verification.worstConstraint == "sun_avoidance");
    }
}

TEST_CASE("Examples B-E, coupled maneuver, four vehicles: feasible, cheaper, above the bound", "[smoothing]")
{
    REQUIRE(seeded);
    for (const char *name :
         {"example_b", "example_c", "example_d", "example_e", "coupled_maneuver", "four_vehicles"})
    {
        INFO(name);
        FormationSetup setup(smoothing_test::scenario(name));
        const auto path = smoothing_test::planned(setup, 20.0);
        REQUIRE(path.getStateCount() >= 2);
        REQUIRE(setup.verifyPath(path).valid);
        for (const CostType cost : {CostType::L1, CostType::Quadratic})
        {
            INFO(costTypeName(cost));
            const SmoothingResult r = smooth(setup, path, cost);
            checkSound(r);
        }
    }
}

TEST_CASE("Progress callback and options", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("example_a"));
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(setup.getScenario());
    IpoptSmoother smoother(setup);
    smoother.setCostType(CostType::Quadratic);
    int calls = 0, lastIteration = -1;
    bool finite = true;
    smoother.setProgressCallback(
        [&](int iteration, double cost, double infeasibility)
        {
            ++calls;
            lastIteration = iteration;
            finite = finite && std::isfinite(cost) && std::isfinite(infeasibility);
        });
    tp.setProfile(TimeParameterization::Profile::ConstantSpeed);
    const SmoothingResult r = smoother.smooth(tp.compute(smoothing_test::path(setup)));
    CHECK(calls == r.iterations + 1);  // iteration 0 is the start
    CHECK(lastIteration == r.iterations);
    CHECK(finite);
    // Out-of-range options are refused, naming the field; the smoother keeps its options.
    const auto refused = [&](auto change, const std::string &field)
    {
        IpoptSmoother::SolverOptions options;
        change(options);
        try
        {
            smoother.setSolverOptions(options);
            return false;
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what()).find("SolverOptions::" + field) != std::string::npos;
        }
    };
    CHECK(refused([](auto &o) { o.maxIterations = 0; }, "maxIterations"));
    CHECK(refused([](auto &o) { o.printLevel = 13; }, "printLevel"));
    CHECK(refused([](auto &o) { o.acceptableIterations = 0; }, "acceptableIterations"));
    CHECK(refused([](auto &o) { o.mumpsPivotOrder = 8; }, "mumpsPivotOrder"));
    CHECK(smoother.getSolverOptions().maxIterations == 3000);
    IpoptSmoother::RoundOptions rounds;
    rounds.trustRegion = -1.0;
    CHECK_THROWS_AS(smoother.setRoundOptions(rounds), std::invalid_argument);
    IpoptSmoother::SweepOptions sweeps;
    sweeps.maxSweeps = 0;
    CHECK_THROWS_AS(smoother.setSweepOptions(sweeps), std::invalid_argument);
    CHECK_THROWS_AS(
        smoother.smooth(Trajectory(10, 1.0, {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()},
                                   DynamicsModel::create(Scenario::Dynamics::Euler))),
        std::invalid_argument);
}

TEST_CASE("An ipopt.opt in the working directory is not read", "[smoothing]")
{
    // Ipopt's Initialize() reads ./ipopt.opt by default: a stray file would change every result.
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const ompl::geometric::PathGeometric path = smoothing_test::path(setup);
    const SmoothingResult reference = smooth(setup, path, CostType::L1);
    REQUIRE(reference.iterations > 1);

    /** Runs in a scratch directory holding \a options as ipopt.opt; removes it and restores the working
        directory also when smoothing throws. */
    struct ScratchDirectory
    {
        std::filesystem::path before = std::filesystem::current_path();
        std::filesystem::path dir = std::filesystem::temp_directory_path() / "ompl_formation_ipopt_opt";
        explicit ScratchDirectory(const std::string &options)
        {
            std::filesystem::create_directories(dir);
            std::ofstream(dir / "ipopt.opt") << options;
            std::filesystem::current_path(dir);
        }
        ~ScratchDirectory()
        {
            std::filesystem::current_path(before);
            std::filesystem::remove_all(dir);
        }
    };
    SmoothingResult r;
    {
        const ScratchDirectory scratch("max_iter 1\n");
        r = smooth(setup, path, CostType::L1);
    }
    CHECK(r.status == reference.status);
    CHECK(r.iterations == reference.iterations);
    CHECK(r.costAfter == reference.costAfter);
}

namespace
{
    /** A smoother whose "optimizer" returns a fixed trajectory, to test the acceptance rules. */
    class FixedSmoother : public Smoother
    {
      public:
        FixedSmoother(const FormationSetup &setup, Trajectory output)
            : Smoother(setup), output_(std::move(output))
        {
        }
        std::string getName() const override { return "fixed"; }

      protected:
        Candidate optimize(const Trajectory &) override { return {output_, "fixed: done", 1}; }

      private:
        Trajectory output_;
    };
}  // namespace

TEST_CASE("Fallback: an infeasible or costlier optimizer result is not returned", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(setup.getScenario());
    const Trajectory initial = tp.compute(smoothing_test::simpleManeuverPath(setup));
    // The straight slew sweeps body X through the sun: cheaper, but violates the constraint.
    const Trajectory straight = tp.compute(smoothing_test::path(setup));
    FixedSmoother cheat(setup, straight);
    const SmoothingResult r = cheat.smooth(initial);
    CHECK(r.fallback.find("fails verification") != std::string::npos);
    CHECK(r.feasible);
    CHECK(r.costAfter == r.costBefore);
    CHECK(r.trajectory.at(20, 0).position == initial.at(20, 0).position);

    FixedSmoother worse(setup, initial);
    const SmoothingResult same = worse.smooth(initial);
    CHECK(same.fallback.empty());  // equal cost is accepted
    CHECK(same.status == "fixed: done");
}
