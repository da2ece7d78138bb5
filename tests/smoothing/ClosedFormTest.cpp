// A single spacecraft translating with no path constraints (issue 4): the optimal costs in closed form.
//
// D = r(K) - r(0) = (3, 4, 12): |D|_1 = 19, |D|^2 = 169; K = 20 steps of dt = 0.5 s (T = 10 s); no turn.
// Velocity slots k = 1..K-1 (r(1) = r(0), r-dot(K) = 0), sum_k dt v_k = D.
// - L1 (Eq. 2.30, 1-norm): per axis sum_k |v_{k+1} - v_k| >= 2 max_k |v_k| >= 2 |D_c| / ((K-1) dt), so
//   J >= 2 |D|_1 / ((K-1) dt) = 2 * 19 / (19 * 0.5) = 4, attained by constant speed (one push, one stop).
//   Under zoh (held inputs, Eq. 2.18) D = dt sum_k (v_k + v_{k+1}) / 2 = dt sum_{k=1..K-1} v_k as well,
//   so the bound and its argument are the same.
// - Quadratic (Eq. 2.35): minimize sum (v_{k+1} - v_k)^2 / dt with sum v_k = D / dt; the Lagrange
//   condition makes the second difference constant, v_k = c k (K - k), c = 6 D / (dt K (K^2 - 1)), and
//   J = 12 |D|^2 / (dt^3 K (K^2 - 1)) = 12 * 169 / (0.125 * 20 * 399) = 2028 / 997.5 = 2.0330827...
//   Under zoh D = dt^2 sum_k (K - 1/2 - k) a_k with sum_k a_k = 0, so a_k = mu ((K-1)/2 - k), the same J,
//   and v_k = dt mu k (K - k) / 2: the same velocities.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <catch2/catch.hpp>

#include <memory>
#include <utility>
#include <vector>

using namespace ompl_formation;

namespace
{
    const char *const translation = R"(
name: closed_form_translation
description: one spacecraft, pure translation, no constraints (closed-form optimum)
seed_reference: "section 2.2.2, Eqs. 2.30 and 2.35"
workspace: {lower: [-5, -5, -5], upper: [10, 10, 20]}
collision_radius: 0
safety_margin: 0.02
spacecraft:
  - name: sc1
    start: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [3, 4, 12], attitude: {quaternion: [0, 0, 0, 1]}}
smoother: {total_time: 10, time_step: 0.5}
)";

    /** The problem with dynamics model \a dynamics. */
    Scenario problem(Scenario::Dynamics dynamics)
    {
        Scenario s = ScenarioLoader::parse(translation, "closed_form");
        s.dynamics = dynamics;
        return s;
    }

    SmoothingResult run(Smoother &smoother, const FormationSetup &setup, CostType cost)
    {
        // Start from the profile that is optimal for the other cost, so that there is work to do.
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        tp.setProfile(
            TimeParameterization::profileFor(cost == CostType::L1 ? CostType::Quadratic : CostType::L1));
        smoother.setCostType(cost);
        return smoother.smooth(tp.compute(smoothing_test::path(setup)));
    }
}  // namespace

TEST_CASE("Closed form: one spacecraft translating, L1 optimum 2 |D|_1 / ((K-1) dt) = 4", "[smoothing]")
{
    FormationSetup setup(problem(Scenario::Dynamics::Zoh)), euler(problem(Scenario::Dynamics::Euler));
    IpoptSmoother ipopt(setup), ipoptEuler(euler);
    SlpSmoother slp(euler);
    const std::vector<std::pair<Smoother *, const FormationSetup *>> runs = {
        {&ipopt, &setup}, {&ipoptEuler, &euler}, {&slp, &euler}};
    for (const auto &[s, on] : runs)
    {
        INFO(s->getName() << " " << on->getScenario().name);
        const SmoothingResult r = run(*s, *on, CostType::L1);
        CHECK(r.trajectory.numSteps() == 20);
        CHECK(r.feasible);
        CHECK(r.costLowerBound == Approx(4.0).epsilon(1e-12));
        CHECK(r.costAfter == Approx(4.0).epsilon(1e-5));
        CHECK(r.costBefore > 4.0 * 1.05);
    }
}

TEST_CASE("Closed form: one spacecraft translating, quadratic optimum 12 |D|^2 / (dt^3 K (K^2-1))",
          "[smoothing]")
{
    FormationSetup setup(problem(Scenario::Dynamics::Zoh)), euler(problem(Scenario::Dynamics::Euler));
    const double optimum = 2028.0 / 997.5;
    for (const FormationSetup *on : {&setup, &euler})
    {
        IpoptSmoother ipopt(*on);
        const SmoothingResult r = run(ipopt, *on, CostType::Quadratic);
        INFO(r.trajectory.model().name());
        CHECK(r.feasible);
        CHECK(r.costLowerBound == Approx(optimum).epsilon(1e-12));
        CHECK(r.costAfter == Approx(optimum).epsilon(1e-6));
        // The quadratic optimum has parabolic speed: the middle velocity slot, k = 10, is c k (K - k)
        // with c = 6 D / (dt K (K^2 - 1)): v_10 = 600 D / 3990 (both models, see above).
        const Eigen::Vector3d d(3.0, 4.0, 12.0);
        CHECK((r.trajectory.at(10, 0).velocity - 600.0 / 3990.0 * d).norm() < 1e-4);
    }

    // The SLP smoother only linearizes the quadratic cost (LP steps end on the trust-region box): it
    // lowers the cost but stalls above the optimum (docs/smoothing.md); its L1 result above is exact.
    SlpSmoother slp(euler);
    const SmoothingResult s = run(slp, euler, CostType::Quadratic);
    CHECK(s.feasible);
    CHECK(s.costAfter < s.costBefore);
    CHECK(s.costAfter >= optimum);
}
