// The per-spacecraft convex program of ScpSmoother (private ScpSubproblem): its rows are the held-input
// motion linearized, checked against exact propagations of perturbed inputs.
#include "ScpSubproblem.h"

#include "ompl_formation/smoothing/ZohDynamics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace ompl_formation;

namespace
{
    /** One tumbling spacecraft (non-spherical inertia) under varying held inputs, K = 12, dt = 0.5, its
        last two steps steered to rest where the motion would have taken it. */
    Trajectory tumbling()
    {
        const auto model = std::make_shared<ZohDynamics>();
        Trajectory t(12, 0.5, {Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal()}, model);
        t.at(0, 0).position = Eigen::Vector3d(1.0, -2.0, 0.5);
        t.at(0, 0).attitude =
            Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 2).normalized()));
        for (unsigned int k = 0; k < 12; ++k)
        {
            t.at(k, 0).force = Eigen::Vector3d(0.1 * std::sin(k), -0.05, 0.02 * k);
            t.at(k, 0).torque = Eigen::Vector3d(0.3 * std::cos(0.5 * k), 0.2, -0.1 * std::sin(k));
        }
        t.rebuild();
        const Eigen::Vector3d end = t.at(12, 0).position;
        const Eigen::Quaterniond turned = t.at(12, 0).attitude;
        REQUIRE(model->steerToRest(t, 0, end, turned) < 1e-12);
        return t;
    }

    /** The largest residual of the program's equality rows at \a x. */
    double equalityResidual(const InteriorPointQp::Problem &qp, const Eigen::VectorXd &x)
    {
        return (qp.A * x - qp.b).lpNorm<Eigen::Infinity>();
    }

    /** The program about \a t with generous trust regions, ending where \a t ends. */
    std::unique_ptr<ScpSubproblem> programAbout(const Trajectory &t, CostType cost)
    {
        const auto &model = static_cast<const ZohDynamics &>(t.model());
        return std::make_unique<ScpSubproblem>(t, 0, model.integrator(), cost, t.at(12, 0).position,
                                               t.at(12, 0).attitude, Eigen::Vector3d::Constant(-50.0),
                                               Eigen::Vector3d::Constant(50.0), 10.0, 1.0);
    }
}  // namespace

TEST_CASE("ScpSubproblem: the current motion is a feasible point of its program", "[smoothing]")
{
    const Trajectory t = tumbling();
    for (const CostType cost : {CostType::L1, CostType::Quadratic})
    {
        const auto program = programAbout(t, cost);
        const InteriorPointQp::Problem qp = program->problem();
        const Eigen::VectorXd x = program->point(t);
        CHECK(equalityResidual(qp, x) < 1e-12);
        CHECK((qp.G * x - qp.h).maxCoeff() < 1e-12);
        // The program's cost at the current point is the spacecraft's smoothing cost.
        CHECK(0.5 * x.dot(qp.P * x) + qp.q.dot(x) == Approx(program->currentCost()).epsilon(1e-12));
    }
}

TEST_CASE("ScpSubproblem: its dynamics rows are the exact held-input motion to first order", "[smoothing]")
{
    // Perturb every force and torque by h d and propagate exactly: the rows' residual at the new motion
    // is the linearization error, O(h^2) (the translation rows exactly 0), so halving h quarters it.
    const Trajectory t = tumbling();
    const auto program = programAbout(t, CostType::L1);
    const InteriorPointQp::Problem qp = program->problem();
    const auto residualAt = [&](double h)
    {
        Trajectory moved = t;
        for (unsigned int k = 0; k < 12; ++k)
        {
            moved.at(k, 0).force += h * Eigen::Vector3d(1.0, -0.5, 0.25);
            moved.at(k, 0).torque += h * Eigen::Vector3d(-0.4, 1.0, 0.7 * std::cos(k));
        }
        moved.rebuild();
        // The end rows fix the goal; only the dynamics rows (after the 12 start rows, 12 per step) count.
        const Eigen::VectorXd r = qp.A * program->point(moved) - qp.b;
        return r.segment(12, 12 * 12).lpNorm<Eigen::Infinity>();
    };
    const double coarse = residualAt(1e-3), fine = residualAt(5e-4);
    CHECK(coarse < 1e-4);
    CHECK(fine == Approx(coarse / 4.0).epsilon(0.1));
}

TEST_CASE("ScpSubproblem: a control point row reads the middle of the step's parabola", "[smoothing]")
{
    // Row on control point 1 of step 3: a . (r(3) + v(3) dt / 2) >= b, tight at the current motion.
    const Trajectory t = tumbling();
    const auto program = programAbout(t, CostType::L1);
    const Eigen::Vector3d a(0.6, 0.0, 0.8);
    const Eigen::Vector3d middle = t.at(3, 0).position + 0.25 * t.at(3, 0).velocity;
    program->addControlPointRow(3, 1, a, a.dot(middle));
    const InteriorPointQp::Problem qp = program->problem();
    const Eigen::VectorXd x = program->point(t);
    const Eigen::Index row = qp.G.rows() - 1;
    CHECK((qp.G.row(row) * x)(0) - qp.h(row) == Approx(0.0).margin(1e-12));
    // Rows on the fixed ends are constants and are not written.
    const Eigen::Index rows = qp.G.rows();
    program->addControlPointRow(0, 0, a, 0.0);
    program->addControlPointRow(11, 2, a, 0.0);
    CHECK(program->problem().G.rows() == rows);
}

TEST_CASE("ScpSubproblem: its stage map gives the sparse LDL' solution by the stage recursion", "[smoothing]")
{
    // The program about the tumbling motion, moved towards another end (so that the solution is not the
    // current point), with a control point row and an elastic point row (its shortfall in stage 5).
    const Trajectory t = tumbling();
    const auto &model = static_cast<const ZohDynamics &>(t.model());
    for (const CostType cost : {CostType::L1, CostType::Quadratic})
    {
        ScpSubproblem program(t, 0, model.integrator(), cost,
                              t.at(12, 0).position + Eigen::Vector3d(0.5, 0, 0), t.at(12, 0).attitude,
                              Eigen::Vector3d::Constant(-50.0), Eigen::Vector3d::Constant(50.0), 10.0, 1.0);
        const Eigen::Vector3d a(0.6, 0.0, 0.8);
        program.addControlPointRow(3, 1, a, a.dot(t.at(3, 0).position + 0.25 * t.at(3, 0).velocity));
        Eigen::Matrix<double, 6, 1> g;
        g << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
        program.addPointRow(5, g, 0.2, 0.5, 10.0);
        const InteriorPointQp::Problem qp = program.problem();
        REQUIRE(qp.stages.size() == static_cast<std::size_t>(qp.q.size()));
        CHECK(qp.stages.back() == 5);             // the shortfall
        CHECK(qp.stages[qp.q.size() - 2] == 12);  // w(K)
        std::vector<InteriorPointQp::Solution> solutions;
        for (const auto kind :
             {InteriorPointQp::KktSolver::SparseLdlt, InteriorPointQp::KktSolver::StageRecursion})
        {
            InteriorPointQp solver;
            InteriorPointQp::Settings settings;
            settings.kktSolver = kind;
            solver.setSettings(settings);
            solutions.push_back(solver.solve(qp));
            REQUIRE(solutions.back().status == InteriorPointQp::Status::Solved);
        }
        const double scale = 1.0 + solutions[0].x.lpNorm<Eigen::Infinity>();
        CHECK((solutions[1].x - solutions[0].x).lpNorm<Eigen::Infinity>() < 1e-5 * scale);
        CHECK(solutions[1].objective == Approx(solutions[0].objective).epsilon(1e-6));
        CHECK(equalityResidual(qp, solutions[1].x) < 1e-7);
    }
}
