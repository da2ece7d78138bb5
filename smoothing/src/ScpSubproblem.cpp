#include "ScpSubproblem.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ompl_formation
{
    namespace
    {
        /** The rotation vector of the unit quaternion \a q (angle in [0, pi]). */
        Eigen::Vector3d rotationVector(Eigen::Quaterniond q)
        {
            if (q.w() < 0.0)
                q.coeffs() = -q.coeffs();
            const Eigen::AngleAxisd angleAxis(q);
            return angleAxis.angle() * angleAxis.axis();
        }
    }  // namespace

    ScpSubproblem::ScpSubproblem(const Trajectory &current, unsigned int i,
                                 const HeldInputDynamics &integrator, CostType cost,
                                 const Eigen::Vector3d &goalPosition, const Eigen::Quaterniond &goalAttitude,
                                 const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                 double positionRegion, double attitudeRegion)
        : current_(current),
          i_(i),
          numSteps_(current.numSteps()),
          dt_(current.timeStep()),
          cost_(cost),
          stride_(cost == CostType::L1 ? 24 : 18),
          numVariables_(static_cast<int>(current.numSteps()) * stride_ + 12),
          positionRegion_(positionRegion),
          attitudeRegion_(attitudeRegion)
    {
        assert(numSteps_ >= 2);
        const unsigned int last = numSteps_;
        const double dt = dt_;
        const Eigen::Matrix3d &inertia = current.inertia(i);

        // The first state is fixed: r, v, w as they are, phi = 0.
        const SpacecraftSample &first = current.at(0, i);
        for (int c = 0; c < 3; ++c)
        {
            addEquality({{var(0, position + c), 1.0}}, first.position(c));
            addEquality({{var(0, velocity + c), 1.0}}, first.velocity(c));
            addEquality({{var(0, attitude + c), 1.0}}, 0.0);
            addEquality({{var(0, rate + c), 1.0}}, first.rate(c));
        }

        for (unsigned int k = 0; k < last; ++k)
        {
            const SpacecraftSample &now = current.at(k, i);
            for (int c = 0; c < 3; ++c)
            {
                addEquality({{var(k + 1, position + c), 1.0},
                             {var(k, position + c), -1.0},
                             {var(k, velocity + c), -dt},
                             {var(k, force + c), -0.5 * dt * dt}},
                            0.0);
                addEquality(
                    {{var(k + 1, velocity + c), 1.0}, {var(k, velocity + c), -1.0}, {var(k, force + c), -dt}},
                    0.0);
            }
            const HeldInputDynamics::Rotation step =
                integrator.rotate(inertia, now.rate, now.torque, dt, dt, true);
            // psi = 2 vec(conj(p) * dp): the body-frame turn a change of (w, M) adds to the step's turn.
            const Eigen::Vector4d conjugate(-step.turn(0), -step.turn(1), -step.turn(2), step.turn(3));
            Eigen::Matrix4d left;
            HeldInputDynamics::compose(conjugate, step.turn, nullptr, &left);
            const Eigen::Matrix<double, 3, 6> psi = 2.0 * (left * step.dTurn).topRows<3>();
            const Eigen::Matrix<double, 3, 6> turn = current.at(k + 1, i).attitude.toRotationMatrix() * psi;
            Eigen::Matrix<double, 6, 1> inputs;
            inputs << now.rate, now.torque;
            const Eigen::Vector3d turnOffset = -turn * inputs;
            const Eigen::Vector3d rateOffset = step.rate - step.dRate * inputs;
            for (int c = 0; c < 3; ++c)
            {
                std::vector<std::pair<int, double>> phiRow{{var(k + 1, attitude + c), 1.0},
                                                           {var(k, attitude + c), -1.0}};
                std::vector<std::pair<int, double>> rateRow{{var(k + 1, rate + c), 1.0}};
                for (int j = 0; j < 3; ++j)
                {
                    phiRow.emplace_back(var(k, rate + j), -turn(c, j));
                    phiRow.emplace_back(var(k, torque + j), -turn(c, 3 + j));
                    rateRow.emplace_back(var(k, rate + j), -step.dRate(c, j));
                    rateRow.emplace_back(var(k, torque + j), -step.dRate(c, 3 + j));
                }
                addEquality(phiRow, turnOffset(c));
                addEquality(rateRow, rateOffset(c));
            }

            // The cost's terms of this step.
            currentCost_ += dt * SmoothingCost::inputTerm(now, cost);
            if (cost == CostType::L1)
                for (int c = 0; c < 3; ++c)
                    for (const auto &[input, bound] :
                         {std::pair<int, int>{force, forceBound}, {torque, torqueBound}})
                    {
                        addInequality({{var(k, input + c), 1.0}, {var(k, bound + c), -1.0}}, 0.0);
                        addInequality({{var(k, input + c), -1.0}, {var(k, bound + c), -1.0}}, 0.0);
                    }
        }

        // Rest at the goal; phi(K) is the turn that remains from q-bar(K) to the goal (about 0: the
        // current trajectory is steered to rest there).
        const Eigen::Vector3d endTurn =
            rotationVector(goalAttitude * current.at(last, i).attitude.conjugate());
        for (int c = 0; c < 3; ++c)
        {
            addEquality({{var(last, position + c), 1.0}}, goalPosition(c));
            addEquality({{var(last, velocity + c), 1.0}}, 0.0);
            addEquality({{var(last, attitude + c), 1.0}}, endTurn(c));
            addEquality({{var(last, rate + c), 1.0}}, 0.0);
        }

        // Trust region and workspace on the free control points, trust region on the free attitudes.
        for (unsigned int k = 1; k < last; ++k)
        {
            for (unsigned int point = 0; point < 2; ++point)
                for (int c = 0; c < 3; ++c)
                {
                    const double now = currentControlPoint(k, point, c);
                    addInequality(controlPoint(k, point, c, 1.0), now + positionRegion);
                    addInequality(controlPoint(k, point, c, -1.0), -(now - positionRegion));
                    // A wall out of reach of the trust region needs no row.
                    if (upper(c) - now <= positionRegion)
                        addInequality(controlPoint(k, point, c, 1.0), std::max(upper(c), now));
                    if (now - lower(c) <= positionRegion)
                        addInequality(controlPoint(k, point, c, -1.0), -std::min(lower(c), now));
                }
            const Eigen::Vector3d &w = current.at(k, i).rate;
            for (int c = 0; c < 3; ++c)
            {
                addInequality({{var(k, attitude + c), 1.0}}, attitudeRegion);
                addInequality({{var(k, attitude + c), -1.0}}, attitudeRegion);
                addInequality({{var(k, rate + c), 1.0}}, w(c) + attitudeRegion / dt);
                addInequality({{var(k, rate + c), -1.0}}, -(w(c) - attitudeRegion / dt));
            }
        }
    }

    void ScpSubproblem::addEquality(const std::vector<std::pair<int, double>> &terms, double value)
    {
        const int row = static_cast<int>(equalityValues_.size());
        for (const auto &[column, coefficient] : terms)
            equalities_.emplace_back(row, column, coefficient);
        equalityValues_.push_back(value);
    }

    void ScpSubproblem::addInequality(const std::vector<std::pair<int, double>> &terms, double upper)
    {
        const int row = static_cast<int>(inequalityBounds_.size());
        for (const auto &[column, coefficient] : terms)
            inequalities_.emplace_back(row, column, coefficient);
        inequalityBounds_.push_back(upper);
    }

    std::vector<std::pair<int, double>> ScpSubproblem::controlPoint(unsigned int k, unsigned int point, int c,
                                                                    double scale) const
    {
        switch (point)
        {
            case 0:
                return {{var(k, position + c), scale}};
            case 1:
                return {{var(k, position + c), scale}, {var(k, velocity + c), 0.5 * dt_ * scale}};
            default:
                return {{var(k + 1, position + c), scale}};
        }
    }

    double ScpSubproblem::currentControlPoint(unsigned int k, unsigned int point, int c) const
    {
        const SpacecraftSample &s = current_.at(point == 2 ? k + 1 : k, i_);
        return s.position(c) + (point == 1 ? 0.5 * dt_ * s.velocity(c) : 0.0);
    }

    void ScpSubproblem::addControlPointRow(unsigned int k, unsigned int point, const Eigen::Vector3d &a,
                                           double b)
    {
        // Control points of the fixed ends (r(0), r(0) + v(0) dt / 2, r(K)) cannot move: their rows are
        // constants the caller made hold (no terms).
        std::vector<std::pair<int, double>> terms;
        controlPointTerms(k, point, -a, 0, terms);
        if (!terms.empty())
            addInequality(terms, -b);
    }

    double ScpSubproblem::controlPointTerms(unsigned int k, unsigned int point, const Eigen::Vector3d &a,
                                            int offset, std::vector<std::pair<int, double>> &terms) const
    {
        assert(k < numSteps_ && point < 3);
        double fixed = 0.0;
        const bool end = (k == 0 && point < 2) || (k + 1 == numSteps_ && point == 2);
        for (int c = 0; c < 3; ++c)
        {
            if (end)
                fixed += a(c) * currentControlPoint(k, point, c);
            else
                for (const auto &[column, coefficient] : controlPoint(k, point, c, a(c)))
                    terms.emplace_back(column + offset, coefficient);
        }
        return fixed;
    }

    void ScpSubproblem::addPointRow(unsigned int k, const Eigen::Matrix<double, 6, 1> &g, double b,
                                    double shortfall, double penalty)
    {
        assert(k >= 1 && k < numSteps_);
        std::vector<std::pair<int, double>> terms;
        if (shortfall > 0.0)
        {
            const int sigma = numVariables_ + static_cast<int>(shortfallPenalty_.size());
            shortfallPenalty_.push_back(penalty);
            shortfallStage_.push_back(static_cast<int>(k));
            terms.emplace_back(sigma, -1.0);
            addInequality({{sigma, -1.0}}, 0.0);
            addInequality({{sigma, 1.0}}, shortfall);
        }
        const double offset = pointTerms(k, -g, 0, terms);
        addInequality(terms, -b + offset);
    }

    double ScpSubproblem::pointTerms(unsigned int k, const Eigen::Matrix<double, 6, 1> &g, int offset,
                                     std::vector<std::pair<int, double>> &terms) const
    {
        assert(k >= 1 && k < numSteps_);
        double value = 0.0;
        for (int c = 0; c < 3; ++c)
        {
            terms.emplace_back(var(k, position + c) + offset, g(c));
            terms.emplace_back(var(k, attitude + c) + offset, g(3 + c));
            value += g(c) * current_.at(k, i_).position(c);
        }
        return value;
    }

    InteriorPointQp::Problem ScpSubproblem::problem() const
    {
        InteriorPointQp::Problem qp;
        const int n = numVariables_ + static_cast<int>(shortfallPenalty_.size());
        qp.q = Eigen::VectorXd::Zero(n);
        for (std::size_t s = 0; s < shortfallPenalty_.size(); ++s)
            qp.q(numVariables_ + static_cast<int>(s)) = shortfallPenalty_[s];
        qp.P.resize(n, n);
        std::vector<Eigen::Triplet<double>> hessian;
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (int c = 0; c < 6; ++c)
            {
                if (cost_ == CostType::L1)
                    qp.q(var(k, forceBound + c)) = dt_;
                else
                    hessian.emplace_back(var(k, force + c), var(k, force + c), 2.0 * dt_);
            }
        qp.P.setFromTriplets(hessian.begin(), hessian.end());
        qp.A.resize(static_cast<int>(equalityValues_.size()), n);
        qp.A.setFromTriplets(equalities_.begin(), equalities_.end());
        qp.b = Eigen::Map<const Eigen::VectorXd>(equalityValues_.data(),
                                                 static_cast<Eigen::Index>(equalityValues_.size()));
        qp.G.resize(static_cast<int>(inequalityBounds_.size()), n);
        qp.G.setFromTriplets(inequalities_.begin(), inequalities_.end());
        qp.h = Eigen::Map<const Eigen::VectorXd>(inequalityBounds_.data(),
                                                 static_cast<Eigen::Index>(inequalityBounds_.size()));
        qp.stages.resize(n);
        for (int j = 0; j < numVariables_; ++j)
            qp.stages[j] = j / stride_;
        std::copy(shortfallStage_.begin(), shortfallStage_.end(), qp.stages.begin() + numVariables_);
        return qp;
    }

    Eigen::VectorXd ScpSubproblem::point(const Trajectory &trajectory) const
    {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(numVariables_ + static_cast<int>(shortfallPenalty_.size()));
        for (unsigned int k = 0; k <= numSteps_; ++k)
        {
            const SpacecraftSample &s = trajectory.at(k, i_);
            x.segment<3>(var(k, position)) = s.position;
            x.segment<3>(var(k, velocity)) = s.velocity;
            x.segment<3>(var(k, attitude)) =
                rotationVector(s.attitude * current_.at(k, i_).attitude.conjugate());
            x.segment<3>(var(k, rate)) = s.rate;
            if (k == numSteps_)
                break;
            x.segment<3>(var(k, force)) = s.force;
            x.segment<3>(var(k, torque)) = s.torque;
            if (cost_ == CostType::L1)
            {
                x.segment<3>(var(k, forceBound)) = s.force.cwiseAbs();
                x.segment<3>(var(k, torqueBound)) = s.torque.cwiseAbs();
            }
        }
        return x;
    }

    void ScpSubproblem::writeInputs(const Eigen::VectorXd &x, Trajectory &trajectory) const
    {
        for (unsigned int k = 0; k < numSteps_; ++k)
        {
            SpacecraftSample &s = trajectory.at(k, i_);
            s.force = x.segment<3>(var(k, force));
            s.torque = x.segment<3>(var(k, torque));
        }
        trajectory.at(numSteps_, i_).force.setZero();
        trajectory.at(numSteps_, i_).torque.setZero();
    }

    std::pair<double, double> ScpSubproblem::regionUse(const Eigen::VectorXd &x) const
    {
        double position = 0.0, turn = 0.0;
        for (unsigned int k = 1; k < numSteps_; ++k)
        {
            for (unsigned int point = 0; point < 2; ++point)
                for (int c = 0; c < 3; ++c)
                {
                    double value = 0.0;
                    for (const auto &[column, coefficient] : controlPoint(k, point, c, 1.0))
                        value += coefficient * x(column);
                    position = std::max(position, std::abs(value - currentControlPoint(k, point, c)));
                }
            turn = std::max(turn, x.segment<3>(var(k, attitude)).lpNorm<Eigen::Infinity>());
        }
        return {position / positionRegion_, turn / attitudeRegion_};
    }
}  // namespace ompl_formation
