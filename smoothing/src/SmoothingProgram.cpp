#include "SmoothingProgram.h"

#include "ompl_formation/smoothing/ZohDynamics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace ompl_formation
{
    namespace
    {
        constexpr double unbounded = std::numeric_limits<double>::infinity();

        Eigen::Quaterniond toQuaternion(const Eigen::Vector4d &q)
        {
            return Eigen::Quaterniond(q(3), q(0), q(1), q(2));
        }

        /** The Jacobian of \a gradient (filling an Eigen::VectorXd of \a size) by central differences,
            moving the values at \a coordinates one at a time: error O(h^2), rounding O(eps / h). */
        template <typename Gradient>
        Eigen::MatrixXd centralDifferences(const std::vector<double *> &coordinates, Eigen::Index size,
                                           Gradient gradient)
        {
            constexpr double h = 1e-5;
            Eigen::VectorXd plus(size), minus(size);
            Eigen::MatrixXd jacobian(size, static_cast<Eigen::Index>(coordinates.size()));
            for (std::size_t a = 0; a < coordinates.size(); ++a)
            {
                double &v = *coordinates[a];
                const double saved = v;
                v = saved + h;
                gradient(plus);
                v = saved - h;
                gradient(minus);
                v = saved;
                jacobian.col(static_cast<Eigen::Index>(a)) = (plus - minus) / (2.0 * h);
            }
            return jacobian;
        }
    }  // namespace

    std::vector<unsigned int> SmoothingProgram::involving(
        const std::vector<unsigned int> &free, const std::vector<FormationConstraintPtr> &constraints)
    {
        std::vector<unsigned int> out;
        for (unsigned int c = 0; c < constraints.size(); ++c)
            for (const unsigned int i : constraints[c]->spacecraft())
                if (std::binary_search(free.begin(), free.end(), i))
                {
                    out.push_back(c);
                    break;
                }
        return out;
    }

    unsigned int SmoothingProgram::firstFreeStep(const Trajectory &trajectory)
    {
        return trajectory.model().type() == Scenario::Dynamics::Zoh ? 1 : 2;
    }

    SmoothingProgram::Scope SmoothingProgram::Scope::unscreened(
        std::vector<unsigned int> free, const Trajectory &trajectory,
        const std::vector<FormationConstraintPtr> &constraints)
    {
        Scope scope;
        const std::vector<unsigned int> rows = involving(free, constraints);
        for (unsigned int k = firstFreeStep(trajectory); k < trajectory.numSteps(); ++k)
            for (const unsigned int c : rows)
                scope.rows.push_back({k, c});
        scope.free = std::move(free);
        return scope;
    }

    SmoothingProgram::Scope SmoothingProgram::Scope::screened(
        const Trajectory &center, const std::vector<FormationConstraintPtr> &constraints,
        std::vector<unsigned int> free, double positionBox, double quaternionBox, double slack)
    {
        Scope scope;
        scope.positionBox = positionBox;
        scope.quaternionBox = quaternionBox;
        // |q - q0| <= 2 quaternionBox (four components); between unit quaternions |q - q0| = 2 sin(phi / 4).
        std::vector<double> move(center.numSpacecraft(), 0.0), turn(center.numSpacecraft(), 0.0);
        for (const unsigned int i : free)
        {
            move[i] = std::sqrt(3.0) * positionBox;
            turn[i] = 4.0 * std::asin(std::min(1.0, quaternionBox));
        }
        const std::vector<unsigned int> candidates = involving(free, constraints);
        for (unsigned int k = firstFreeStep(center); k < center.numSteps(); ++k)
        {
            const FormationSnapshot snapshot = center.snapshot(k);
            for (const unsigned int c : candidates)
                if (constraints[c]->margin(snapshot, ConstraintLimit::Safe) <=
                    constraints[c]->stepBound(snapshot, move, turn) + slack)
                    scope.rows.push_back({k, c});
        }
        scope.free = std::move(free);
        return scope;
    }

    SmoothingProgram::SmoothingProgram(const Trajectory &initial,
                                       const std::vector<FormationConstraintPtr> &constraints,
                                       const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                       CostType cost, Scope scope)
        : initial_(initial),
          constraints_(constraints),
          lower_(lower),
          upper_(upper),
          cost_(cost),
          free_(std::move(scope.free)),
          rows_(std::move(scope.rows)),
          numSpacecraft_(initial.numSpacecraft()),
          numFree_(static_cast<unsigned int>(free_.size())),
          numSteps_(initial.numSteps()),
          dt_(initial.timeStep()),
          zoh_(initial.model().type() == Scenario::Dynamics::Zoh),
          stride_(!zoh_                         ? 7
                  : cost == CostType::Quadratic ? 16
                                                : 13),
          firstFree_(firstFreeStep(initial)),
          start_(initial),
          positionBox_(scope.positionBox),
          quaternionBox_(scope.quaternionBox)
    {
        assert(numSteps_ >= 2);
        if (const auto *model = dynamic_cast<const ZohDynamics *>(&initial.model()))
        {
            // The NLP integrates with fewer Runge-Kutta steps where the turns per step are small: 0.05 rad
            // per step of the integrator keeps it within 1e-10 rad of the model's own (the error falls
            // as the fifth power of the step's turn); the trajectory returned is the model's propagation
            // of the NLP's inputs (finalize_solution), so only the optimizer sees the approximation.
            double turn = 0.0;
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int i = 0; i < numSpacecraft_; ++i)
                    turn = std::max(turn, initial.at(k, i).rate.norm() * dt_);
            const auto substeps = static_cast<unsigned int>(std::ceil(turn / 0.05));
            integrator_ = HeldInputDynamics(std::clamp(substeps, 2u, model->integrator().getSubsteps()));
        }
        // Euler: rest at the start (r-dot(0) = 0, w(0) = 0) is r(1) = r(0), q(1) = q(0).
        if (!zoh_)
            for (unsigned int i = 0; i < numSpacecraft_; ++i)
            {
                start_.at(1, i).position = start_.at(0, i).position;
                start_.at(1, i).attitude = start_.at(0, i).attitude;
            }
        start_.rebuild();
        slot_.assign(numSpacecraft_, -1);
        for (unsigned int s = 0; s < numFree_; ++s)
        {
            assert(free_[s] < numSpacecraft_ && slot_[free_[s]] < 0);
            slot_[free_[s]] = static_cast<int>(s);
        }
        // The constraints' gradients have fixed sparsity patterns (collisions: positions only; absolute
        // pointing: one attitude), found once per constraint by evaluating the gradient at the start.
        constraintInvolved_.resize(constraints_.size());
        constraintCoordinates_.resize(constraints_.size());
        for (const PathRow &row : rows_)
        {
            assert(isFree(row.step) && row.constraint < constraints_.size());
            // Found already; a degenerate point (e.g. coincident centres) emits none: try the next row.
            std::vector<unsigned int> &pattern = constraintCoordinates_[row.constraint];
            if (!pattern.empty())
                continue;
            const FormationConstraint &constraint = *constraints_[row.constraint];
            constraintInvolved_[row.constraint] = freeInvolved(constraint);
            assert(!constraintInvolved_[row.constraint].empty());
            scratch_.clear();
            constraint.gradient(start_.snapshot(row.step), AttitudeCoordinates::Quaternion, scratch_, 0);
            for (const GradientEntry &g : scratch_)
                if (slot_[g.index / 7] >= 0)
                    pattern.push_back(static_cast<unsigned int>(g.index));
            std::sort(pattern.begin(), pattern.end());
            pattern.erase(std::unique(pattern.begin(), pattern.end()), pattern.end());
        }
        splitBase_ = static_cast<std::size_t>(numSteps_ + 1) * numFree_ * stride_;
        numVariables_ =
            splitBase_ + (cost_ == CostType::L1 ? static_cast<std::size_t>(numSteps_) * numFree_ * 12 : 0);
        // The fixed spacecraft's entries of the snapshots never change.
        snapshots_.resize(numSteps_ + 1);
        for (unsigned int k = 0; k <= numSteps_; ++k)
        {
            snapshots_[k].resize(numSpacecraft_);
            for (unsigned int i = 0; i < numSpacecraft_; ++i)
                snapshots_[k].set(i, start_.at(k, i).position, start_.at(k, i).attitude);
        }
        if (zoh_)
            rotations_.resize(static_cast<std::size_t>(numSteps_) * numFree_);
        else
            inputs_.resize(static_cast<std::size_t>(numSteps_) * numFree_);
        buildStructure();
    }

    std::vector<unsigned int> SmoothingProgram::freeInvolved(const FormationConstraint &constraint) const
    {
        std::vector<unsigned int> involved;
        for (const unsigned int i : constraint.spacecraft())
            if (slot_[i] >= 0)
                involved.push_back(i);
        return involved;
    }

    SmoothingProgram::HessianBlock SmoothingProgram::makeBlock(std::vector<std::size_t> vars,
                                                               EntrySlots &slots)
    {
        HessianBlock block;
        block.vars = std::move(vars);
        block.slots.resize(block.vars.size() * (block.vars.size() + 1) / 2);
        for (std::size_t a = 0; a < block.vars.size(); ++a)
            for (std::size_t b = 0; b <= a; ++b)
            {
                const auto row = static_cast<int>(std::max(block.vars[a], block.vars[b]));
                const auto col = static_cast<int>(std::min(block.vars[a], block.vars[b]));
                const std::size_t key = static_cast<std::size_t>(row) * numVariables_ + col;
                const auto [slot, added] = slots.try_emplace(key, hessianEntries_.size());
                if (added)
                    hessianEntries_.push_back({row, col});
                block.slots[a * (a + 1) / 2 + b] = slot->second;
            }
        return block;
    }

    void SmoothingProgram::buildHessianStructure()
    {
        // Blocks overlap (the collision rows of one step share positions): overlapping entries share a
        // slot, since Ipopt hands duplicates on to MUMPS, which sorts and assembles them at every
        // factorization.
        hessianEntries_.clear();
        EntrySlots slots;
        for (unsigned int k = 0; k < numSteps_ && zoh_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                // The rotation rows of step k: q(k), w(k) and the variables of M(k); the quadratic cost
                // of the force: r-dot(k), r-dot(k+1).
                std::vector<std::size_t> rotation;
                std::array<std::vector<std::pair<std::size_t, double>>, 10> expansion;
                for (unsigned int c = 0; c < 7; ++c)
                {
                    expansion[c] = {{rotation.size(), 1.0}};
                    rotation.push_back(var(k, s, c < 4 ? 3 + c : rateColumn + c - 4));
                }
                for (unsigned int c = 0; c < 3; ++c)
                    for (const auto &[v, sign] : torqueVariables(k, s, c))
                    {
                        expansion[7 + c].push_back({rotation.size(), sign});
                        rotation.push_back(v);
                    }
                rotationBlocks_.push_back(makeBlock(rotation, slots));
                rotationExpansion_.push_back(expansion);
                if (cost_ == CostType::Quadratic)
                {
                    std::vector<std::size_t> velocities;
                    for (unsigned int m = 0; m < 2; ++m)
                        for (unsigned int c = 0; c < 3; ++c)
                            velocities.push_back(var(k + m, s, velocityColumn + c));
                    inputBlocks_.push_back(makeBlock(velocities, slots));
                }
            }
        for (unsigned int k = 0; k < numSteps_ && !zoh_; ++k)
        {
            const unsigned int span = k + 2 <= numSteps_ ? 3 : 2;
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                std::vector<std::size_t> q, r;
                for (unsigned int m = 0; m < span; ++m)
                    for (unsigned int c = 0; c < 7; ++c)
                        (c < 3 ? r : q).push_back(var(k + m, s, c));
                inputBlocks_.push_back(makeBlock(q, slots));
                if (cost_ == CostType::Quadratic)
                    positionBlocks_.push_back(makeBlock(r, slots));
            }
        }
        for (std::size_t r = 0; r < rows_.size(); ++r)
            pathBlocks_.push_back(makeBlock(rowVariables(r), slots));
    }

    template <typename Gradient>
    void SmoothingProgram::addDifferencedHessian(const HessianBlock &block, double weight, Gradient gradient,
                                                 double *values)
    {
        if (weight == 0.0)
            return;
        const std::size_t n = block.vars.size();
        std::vector<double *> coordinates;
        for (const std::size_t v : block.vars)
            coordinates.push_back(&work_[v]);
        const Eigen::MatrixXd hessian =
            centralDifferences(coordinates, static_cast<Eigen::Index>(n), gradient);
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b <= a; ++b)
                values[block.slots[a * (a + 1) / 2 + b]] += 0.5 * weight * (hessian(a, b) + hessian(b, a));
    }

    std::vector<std::size_t> SmoothingProgram::rowVariables(std::size_t r) const
    {
        std::vector<std::size_t> vars;
        for (const unsigned int code : constraintCoordinates_[rows_[r].constraint])
            vars.push_back(var(rows_[r].step, static_cast<unsigned int>(slot_[code / 7]), code % 7));
        return vars;
    }

    void SmoothingProgram::localGradient(const FormationConstraint &constraint,
                                         const FormationSnapshot &snapshot,
                                         const std::vector<unsigned int> &coordinates, double *out)
    {
        std::fill(out, out + coordinates.size(), 0.0);
        scratch_.clear();
        constraint.gradient(snapshot, AttitudeCoordinates::Quaternion, scratch_, 0);
        for (const GradientEntry &g : scratch_)
        {
            const auto found = std::lower_bound(coordinates.begin(), coordinates.end(), g.index);
            if (found != coordinates.end() && *found == g.index)
                out[found - coordinates.begin()] += g.value;
            else
                assert(slot_[g.index / 7] < 0);  // a fixed spacecraft's coordinate
        }
    }

    void SmoothingProgram::buildStructure()
    {
        entries_.clear();
        int row = 0;
        const auto add = [this](int r, std::size_t col) { entries_.push_back({r, static_cast<int>(col)}); };
        if (zoh_)
            buildZohStructure(row);
        else
            for (unsigned int k = 2; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s, ++row)
                    for (unsigned int c = 3; c < 7; ++c)
                        add(row, var(k, s, c));
        modelRows_ = row;
        for (std::size_t r = 0; r < rows_.size(); ++r, ++row)
            for (const std::size_t v : rowVariables(r))
                add(row, v);
        if (cost_ == CostType::L1)
            for (unsigned int k = 0; k < numSteps_; ++k)
            {
                const unsigned int span = k + 2 <= numSteps_ ? 3 : 2;
                for (unsigned int s = 0; s < numFree_; ++s)
                    // Zoh: the force's rows only; the torque is p - n itself.
                    for (unsigned int c = 0; c < (zoh_ ? 3u : 6u); ++c, ++row)
                    {
                        add(row, positivePart(k, s, c));
                        add(row, negativePart(k, s, c));
                        if (zoh_)
                        {
                            add(row, var(k + 1, s, velocityColumn + c));
                            add(row, var(k, s, velocityColumn + c));
                            continue;
                        }
                        for (unsigned int m = 0; m < span; ++m)
                        {
                            if (c < 3)
                                add(row, var(k + m, s, c));
                            else
                                for (unsigned int d = 3; d < 7; ++d)
                                    add(row, var(k + m, s, d));
                        }
                    }
            }
        numRows_ = row;
    }

    SmoothingProgram::Inputs SmoothingProgram::computeInputs(const double *x, unsigned int k,
                                                             unsigned int s) const
    {
        const bool last = k + 2 > numSteps_;
        const unsigned int k2 = last ? k + 1 : k + 2;
        const unsigned int i = free_[s];
        return StepInputs::compute(
            initial_.inertia(i), dt_, {position(x, k, i), position(x, k + 1, i), position(x, k2, i)},
            {quaternion(x, k, i), quaternion(x, k + 1, i), quaternion(x, k2, i)}, last);
    }

    void SmoothingProgram::update(const double *x)
    {
        if (cachedX_.size() == numVariables_ && std::equal(cachedX_.begin(), cachedX_.end(), x))
            return;
        cachedX_.assign(x, x + numVariables_);
        for (unsigned int k = 0; k <= numSteps_; ++k)
            for (const unsigned int i : free_)
                snapshots_[k].set(i, position(x, k, i), toQuaternion(quaternion(x, k, i)));
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                if (zoh_)
                    rotations_[k * numFree_ + s] =
                        integrator_.rotate(initial_.inertia(free_[s]),
                                           Eigen::Map<const Eigen::Vector3d>(x + var(k, s, rateColumn)),
                                           torqueAt(x, k, s), dt_, dt_, true);
                else
                    inputs_[k * numFree_ + s] = computeInputs(x, k, s);
            }
    }

    void SmoothingProgram::bounds(double *x_l, double *x_u, double *g_l, double *g_u) const
    {
        for (unsigned int k = 0; k <= numSteps_; ++k)
            for (unsigned int f = 0; f < numFree_; ++f)
            {
                const SpacecraftSample &s = start_.at(k, free_[f]);
                const Eigen::Vector4d q = s.attitude.coeffs();
                for (unsigned int c = 7; c < stride_; ++c)
                {
                    // Zoh: rest at both ends, no input after the last step; the rest is free.
                    const std::size_t v = var(k, f, c);
                    const bool fixed = c < torqueColumn ? !isFree(k) : k == numSteps_;
                    x_l[v] = fixed ? 0.0 : -unbounded;
                    x_u[v] = fixed ? 0.0 : unbounded;
                }
                for (unsigned int c = 0; c < 7; ++c)
                {
                    const std::size_t v = var(k, f, c);
                    const double value = c < 3 ? s.position(c) : q(c - 3);
                    // Zoh: q(K) is free and pinned to the goal by the terminal rows (see buildZohStructure).
                    const bool endAttitude = zoh_ && k == numSteps_ && c >= 3;
                    if (endAttitude)
                    {
                        x_l[v] = -unbounded;
                        x_u[v] = unbounded;
                    }
                    else if (!isFree(k))
                        x_l[v] = x_u[v] = value;
                    else if (c < 3)
                    {
                        x_l[v] = std::max(lower_(c), value - positionBox_);
                        x_u[v] = std::min(upper_(c), value + positionBox_);
                    }
                    else
                    {
                        x_l[v] = std::max(-unbounded, value - quaternionBox_);
                        x_u[v] = std::min(unbounded, value + quaternionBox_);
                    }
                }
            }
        for (std::size_t v = splitBase_; v < numVariables_; ++v)
        {
            x_l[v] = 0.0;
            x_u[v] = unbounded;
        }
        for (std::size_t r = 0; r < numRows_; ++r)
        {
            const double model = zoh_ ? 0.0 : 1.0;  // defects vanish; |q|^2 = 1
            g_l[r] = r < modelRows_ ? model : 0.0;
            g_u[r] = r < modelRows_ ? model : r < modelRows_ + rows_.size() ? unbounded : 0.0;
        }
    }

    void SmoothingProgram::startingPoint(double *x, double splitOffset) const
    {
        for (unsigned int k = 0; k <= numSteps_; ++k)
            for (unsigned int f = 0; f < numFree_; ++f)
            {
                const SpacecraftSample &s = start_.at(k, free_[f]);
                Eigen::Map<Eigen::Vector3d>(x + var(k, f, 0)) = s.position;
                Eigen::Map<Eigen::Vector4d>(x + var(k, f, 3)) = s.attitude.coeffs();
                if (zoh_)
                {
                    Eigen::Map<Eigen::Vector3d>(x + var(k, f, velocityColumn)) = s.velocity;
                    Eigen::Map<Eigen::Vector3d>(x + var(k, f, rateColumn)) = s.rate;
                    if (cost_ == CostType::Quadratic)
                        Eigen::Map<Eigen::Vector3d>(x + var(k, f, torqueColumn)) = s.torque;
                }
            }
        if (cost_ == CostType::L1)
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int f = 0; f < numFree_; ++f)
                {
                    const SpacecraftSample &s = start_.at(k, free_[f]);
                    for (unsigned int c = 0; c < 3; ++c)
                    {
                        x[positivePart(k, f, c)] = std::max(s.force(c), 0.0) + splitOffset;
                        x[negativePart(k, f, c)] = std::max(-s.force(c), 0.0) + splitOffset;
                        x[positivePart(k, f, 3 + c)] = std::max(s.torque(c), 0.0) + splitOffset;
                        x[negativePart(k, f, 3 + c)] = std::max(-s.torque(c), 0.0) + splitOffset;
                    }
                }
    }

    bool SmoothingProgram::fits(const Duals &duals) const
    {
        const std::size_t splitRows = numRows_ - modelRows_ - rows_.size();
        return !duals.empty() && duals.lowerBound.size() == numVariables_ &&
               duals.upperBound.size() == numVariables_ && duals.model.size() == modelRows_ &&
               duals.split.size() == splitRows && duals.path.size() == duals.rows.size();
    }

    bool SmoothingProgram::writeMultipliers(const Duals &warm, double *z_L, double *z_U, double *lambda) const
    {
        if (!fits(warm))
            return false;
        std::copy(warm.lowerBound.begin(), warm.lowerBound.end(), z_L);
        std::copy(warm.upperBound.begin(), warm.upperBound.end(), z_U);
        std::copy(warm.model.begin(), warm.model.end(), lambda);
        for (std::size_t r = 0; r < rows_.size(); ++r)
        {
            const auto found = std::lower_bound(warm.rows.begin(), warm.rows.end(), rows_[r]);
            const bool kept = found != warm.rows.end() && !(rows_[r] < *found);
            lambda[modelRows_ + r] =
                kept ? warm.path[static_cast<std::size_t>(found - warm.rows.begin())] : 0.0;
        }
        std::copy(warm.split.begin(), warm.split.end(), lambda + modelRows_ + rows_.size());
        return true;
    }

    SmoothingProgram::Duals SmoothingProgram::multipliers(const double *z_L, const double *z_U,
                                                          const double *lambda) const
    {
        Duals duals;
        const double *path = lambda + modelRows_, *split = path + rows_.size();
        duals.lowerBound.assign(z_L, z_L + numVariables_);
        duals.upperBound.assign(z_U, z_U + numVariables_);
        duals.model.assign(lambda, path);
        duals.rows = rows_;
        duals.path.assign(path, split);
        duals.split.assign(split, lambda + numRows_);
        return duals;
    }

    bool SmoothingProgram::cost(const double *x, double &obj_value)
    {
        double sum = 0.0;
        if (cost_ == CostType::L1)
            for (std::size_t v = splitBase_; v < numVariables_; ++v)
                sum += x[v];
        else if (zoh_)
        {
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s)
                    sum += forceAt(x, k, s).squaredNorm() + torqueAt(x, k, s).squaredNorm();
        }
        else
        {
            update(x);
            for (const Inputs &in : inputs_)
                sum += in.force.squaredNorm() + in.torque.squaredNorm();
        }
        obj_value = dt_ * sum;
        return std::isfinite(obj_value);
    }

    void SmoothingProgram::costGradient(const double *x, double *grad_f)
    {
        std::fill(grad_f, grad_f + numVariables_, 0.0);
        if (cost_ == CostType::L1)
        {
            std::fill(grad_f + splitBase_, grad_f + numVariables_, dt_);
            return;
        }
        if (zoh_)
        {
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s)
                {
                    // dt |T|^2 with T = (v(k+1) - v(k)) / dt, and dt |M|^2.
                    const Eigen::Vector3d force = forceAt(x, k, s);
                    for (unsigned int c = 0; c < 3; ++c)
                    {
                        grad_f[var(k + 1, s, velocityColumn + c)] += 2.0 * force(c);
                        grad_f[var(k, s, velocityColumn + c)] -= 2.0 * force(c);
                        grad_f[var(k, s, torqueColumn + c)] = 2.0 * dt_ * x[var(k, s, torqueColumn + c)];
                    }
                }
            return;
        }
        update(x);
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                const Inputs &in = inputs_[k * numFree_ + s];
                for (unsigned int m = 0; m < in.span; ++m)
                {
                    const Eigen::Vector4d dq = 2.0 * dt_ * in.torqueJac[m].transpose() * in.torque;
                    for (unsigned int c = 0; c < 3; ++c)
                        grad_f[var(k + m, s, c)] += 2.0 * dt_ * in.forceCoeff[m] * in.force(c);
                    for (unsigned int d = 0; d < 4; ++d)
                        grad_f[var(k + m, s, 3 + d)] += dq(d);
                }
            }
    }

    bool SmoothingProgram::rows(const double *x, double *g)
    {
        update(x);
        std::size_t row = 0;
        if (zoh_)
            zohRows(x, g, row);
        else
            for (unsigned int k = 2; k < numSteps_; ++k)
                for (const unsigned int i : free_)
                    g[row++] = quaternion(x, k, i).squaredNorm();
        for (const PathRow &r : rows_)
            g[row++] = constraints_[r.constraint]->margin(snapshots_[r.step], ConstraintLimit::Safe);
        if (cost_ == CostType::L1)
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s)
                {
                    for (unsigned int c = 0; c < (zoh_ ? 3u : 6u); ++c)
                    {
                        const double u = zoh_    ? forceAt(x, k, s)(c)
                                         : c < 3 ? inputs_[k * numFree_ + s].force(c)
                                                 : inputs_[k * numFree_ + s].torque(c - 3);
                        g[row++] = u - x[positivePart(k, s, c)] + x[negativePart(k, s, c)];
                    }
                }
        assert(row == numRows_);
        for (std::size_t r = 0; r < numRows_; ++r)
            if (!std::isfinite(g[r]))
                return false;
        return true;
    }

    void SmoothingProgram::jacobian(const double *x, double *values)
    {
        update(x);
        std::size_t e = 0;
        if (zoh_)
            zohJacobian(x, values, e);
        else
            for (unsigned int k = 2; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s)
                    for (unsigned int c = 3; c < 7; ++c)
                        values[e++] = 2.0 * x[var(k, s, c)];
        for (std::size_t r = 0; r < rows_.size(); ++r)
        {
            const std::vector<unsigned int> &coordinates = constraintCoordinates_[rows_[r].constraint];
            localGradient(*constraints_[rows_[r].constraint], snapshots_[rows_[r].step], coordinates,
                          values + e);
            e += coordinates.size();
        }
        if (cost_ == CostType::L1)
            for (unsigned int k = 0; k < numSteps_; ++k)
                for (unsigned int s = 0; s < numFree_; ++s)
                {
                    for (unsigned int c = 0; c < (zoh_ ? 3u : 6u); ++c)
                    {
                        values[e++] = -1.0;
                        values[e++] = 1.0;
                        if (zoh_)
                        {
                            values[e++] = 1.0 / dt_;
                            values[e++] = -1.0 / dt_;
                            continue;
                        }
                        const Inputs &in = inputs_[k * numFree_ + s];
                        for (unsigned int m = 0; m < in.span; ++m)
                        {
                            if (c < 3)
                                values[e++] = in.forceCoeff[m];
                            else
                                for (unsigned int d = 0; d < 4; ++d)
                                    values[e++] = in.torqueJac[m](c - 3, d);
                        }
                    }
                }
        assert(e == entries_.size());
    }

    const std::vector<SmoothingProgram::Entry> &SmoothingProgram::hessianEntries()
    {
        if (hessianEntries_.empty())
            buildHessianStructure();
        return hessianEntries_;
    }

    void SmoothingProgram::hessian(const double *x, double obj_factor, const double *lambda, double *values)
    {
        hessianEntries();
        update(x);
        std::fill(values, values + hessianEntries_.size(), 0.0);
        work_.assign(x, x + numVariables_);
        const double *l1 = lambda + modelRows_ + rows_.size();
        std::size_t block = 0;
        if (zoh_)
            zohHessian(x, obj_factor, lambda, values);
        for (unsigned int k = 0; k < numSteps_ && !zoh_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s, ++block)
            {
                // Torque terms: obj_factor dt |M|^2 (quadratic) or sum_c lambda_c M_c (L1, the rows u - p +
                // n).
                Eigen::Vector3d mu = Eigen::Vector3d::Zero();
                if (cost_ == CostType::L1)
                    for (unsigned int c = 0; c < 3; ++c)
                    {
                        mu(c) = l1[(static_cast<std::size_t>(k) * numFree_ + s) * 6 + 3 + c];
                    }
                const double weight = cost_ == CostType::L1 ? 1.0 : obj_factor;
                addDifferencedHessian(
                    inputBlocks_[block], weight,
                    [&](Eigen::VectorXd &g)
                    {
                        const Inputs in = computeInputs(work_.data(), k, s);
                        const Eigen::Vector3d d =
                            cost_ == CostType::L1 ? mu : Eigen::Vector3d(2.0 * dt_ * in.torque);
                        for (unsigned int m = 0; m < in.span; ++m)
                            g.segment<4>(4 * m) = in.torqueJac[m].transpose() * d;
                    },
                    values);
                if (cost_ == CostType::Quadratic)
                {
                    // Translation: obj_factor dt |sum_m coeff_m r(k+m)|^2, constant Hessian.
                    const Inputs &in = inputs_[block];
                    const HessianBlock &b = positionBlocks_[block];
                    for (unsigned int m = 0; m < in.span; ++m)
                        for (unsigned int n = 0; n <= m; ++n)
                            for (unsigned int c = 0; c < 3; ++c)
                            {
                                const std::size_t a = 3 * m + c, bb = 3 * n + c;
                                values[b.slots[a * (a + 1) / 2 + bb]] +=
                                    obj_factor * 2.0 * dt_ * in.forceCoeff[m] * in.forceCoeff[n];
                            }
                }
                if (isFree(k))
                {
                    // |q|^2 = 1: 2 lambda I on q(k), the block's first four variables.
                    const double weightUnit = 2.0 * lambda[(k - 2) * numFree_ + s];
                    const HessianBlock &b = inputBlocks_[block];
                    for (std::size_t a = 0; a < 4; ++a)
                        values[b.slots[a * (a + 1) / 2 + a]] += weightUnit;
                }
            }
        for (std::size_t r = 0; r < rows_.size(); ++r)
        {
            const unsigned int k = rows_[r].step;
            const FormationConstraint &constraint = *constraints_[rows_[r].constraint];
            const std::vector<unsigned int> &involved = constraintInvolved_[rows_[r].constraint];
            FormationSnapshot &snap = snapshots_[k];
            addDifferencedHessian(
                pathBlocks_[r], lambda[modelRows_ + r],
                [&](Eigen::VectorXd &g)
                {
                    for (const unsigned int i : involved)
                        snap.set(i, position(work_.data(), k, i),
                                 toQuaternion(quaternion(work_.data(), k, i)));
                    localGradient(constraint, snap, constraintCoordinates_[rows_[r].constraint], g.data());
                },
                values);
            for (const unsigned int i : involved)
                snap.set(i, position(x, k, i), toQuaternion(quaternion(x, k, i)));
        }
    }

    Eigen::Vector3d SmoothingProgram::forceAt(const double *x, unsigned int k, unsigned int s) const
    {
        return (Eigen::Map<const Eigen::Vector3d>(x + var(k + 1, s, velocityColumn)) -
                Eigen::Map<const Eigen::Vector3d>(x + var(k, s, velocityColumn))) /
               dt_;
    }

    Eigen::Vector3d SmoothingProgram::torqueAt(const double *x, unsigned int k, unsigned int s) const
    {
        if (cost_ == CostType::Quadratic)
            return Eigen::Map<const Eigen::Vector3d>(x + var(k, s, torqueColumn));
        Eigen::Vector3d torque;
        for (unsigned int c = 0; c < 3; ++c)
            torque(c) = x[positivePart(k, s, 3 + c)] - x[negativePart(k, s, 3 + c)];
        return torque;
    }

    std::vector<std::pair<std::size_t, double>> SmoothingProgram::torqueVariables(unsigned int k,
                                                                                  unsigned int s,
                                                                                  unsigned int c) const
    {
        if (cost_ == CostType::Quadratic)
            return {{var(k, s, torqueColumn + c), 1.0}};
        return {{positivePart(k, s, 3 + c), 1.0}, {negativePart(k, s, 3 + c), -1.0}};
    }

    HeldInputDynamics::Rotation SmoothingProgram::rotation(const double *x, unsigned int k,
                                                           unsigned int s) const
    {
        const std::size_t index = static_cast<std::size_t>(k) * numFree_ + s;
        const Eigen::Map<const Eigen::Vector3d> rate(x + var(k, s, rateColumn)),
            cachedRate(cachedX_.data() + var(k, s, rateColumn));
        const Eigen::Vector3d torque = torqueAt(x, k, s);
        if (rate == cachedRate && torque == torqueAt(cachedX_.data(), k, s))
            return rotations_[index];
        return integrator_.rotate(initial_.inertia(free_[s]), rate, torque, dt_, dt_, true);
    }

    void SmoothingProgram::buildZohStructure(int &row)
    {
        const auto add = [this](int r, std::size_t col) { entries_.push_back({r, static_cast<int>(col)}); };
        // Per step and free spacecraft: 3 position, 4 attitude and 3 rate defects.
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                for (unsigned int c = 0; c < 3; ++c, ++row)
                    for (const std::size_t v : {var(k + 1, s, c), var(k, s, c), var(k, s, velocityColumn + c),
                                                var(k + 1, s, velocityColumn + c)})
                        add(row, v);
                const auto addInputs = [&](int r)
                {
                    for (unsigned int c = 0; c < 3; ++c)
                        add(r, var(k, s, rateColumn + c));
                    for (unsigned int c = 0; c < 3; ++c)
                        for (const auto &entry : torqueVariables(k, s, c))
                            add(r, entry.first);
                };
                for (unsigned int a = 0; a < 4; ++a, ++row)
                {
                    add(row, var(k + 1, s, 3 + a));
                    for (unsigned int c = 0; c < 4; ++c)
                        add(row, var(k, s, 3 + c));
                    addInputs(row);
                }
                for (unsigned int a = 0; a < 3; ++a, ++row)
                {
                    add(row, var(k + 1, s, rateColumn + a));
                    addInputs(row);
                }
            }
        // The end attitude: the vector part of conj(goal) * q(K) vanishes (3 rows, linear). A fixed q(K)
        // with its 4 defect rows would make the Jacobian rank deficient: the turns are unit, so the
        // defects' components along q conserve |q| from q(0) and one of the 4 rows is redundant.
        for (unsigned int s = 0; s < numFree_; ++s)
            for (unsigned int a = 0; a < 3; ++a, ++row)
                for (unsigned int c = 0; c < 4; ++c)
                    add(row, var(numSteps_, s, 3 + c));
    }

    Eigen::Matrix<double, 3, 4> SmoothingProgram::goalRows(unsigned int s) const
    {
        // conj(goal) * q = Q(conj(goal)) q (Eq. 2.25's matrix); the goal is the initial trajectory's end.
        const Eigen::Quaterniond &goal = initial_.at(numSteps_, free_[s]).attitude;
        return DiscreteDynamics::rateMatrix(goal.conjugate().coeffs()).topRows<3>();
    }

    void SmoothingProgram::zohRows(const double *x, double *g, std::size_t &row) const
    {
        const double half = 0.5 * dt_;
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                const auto at = [&](unsigned int m, unsigned int c) { return x[var(k + m, s, c)]; };
                for (unsigned int c = 0; c < 3; ++c)
                    g[row++] =
                        at(1, c) - at(0, c) - half * (at(0, velocityColumn + c) + at(1, velocityColumn + c));
                const HeldInputDynamics::Rotation &r = rotations_[static_cast<std::size_t>(k) * numFree_ + s];
                const Eigen::Vector4d next =
                    HeldInputDynamics::compose(Eigen::Map<const Eigen::Vector4d>(x + var(k, s, 3)), r.turn);
                for (unsigned int a = 0; a < 4; ++a)
                    g[row++] = at(1, 3 + a) - next(a);
                for (unsigned int a = 0; a < 3; ++a)
                    g[row++] = at(1, rateColumn + a) - r.rate(a);
            }
        for (unsigned int s = 0; s < numFree_; ++s)
        {
            const Eigen::Vector3d error =
                goalRows(s) * Eigen::Map<const Eigen::Vector4d>(x + var(numSteps_, s, 3));
            for (unsigned int a = 0; a < 3; ++a)
                g[row++] = error(a);
        }
    }

    void SmoothingProgram::zohJacobian(const double *x, double *values, std::size_t &e) const
    {
        const unsigned int torqueEntries = cost_ == CostType::Quadratic ? 1 : 2;
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s)
            {
                for (unsigned int c = 0; c < 3; ++c)
                    for (const double v : {1.0, -1.0, -0.5 * dt_, -0.5 * dt_})
                        values[e++] = v;
                const HeldInputDynamics::Rotation &r = rotations_[static_cast<std::size_t>(k) * numFree_ + s];
                Eigen::Matrix4d dq, dturn;
                HeldInputDynamics::compose(Eigen::Map<const Eigen::Vector4d>(x + var(k, s, 3)), r.turn, &dq,
                                           &dturn);
                const HeldInputDynamics::TurnJacobian dz = dturn * r.dTurn;
                // d row / d (w, M), M through its variables: M or (p, n) = (+1, -1).
                const auto addInputs = [&](const auto &jacobian, int a)
                {
                    for (int c = 0; c < 3; ++c)
                        values[e++] = -jacobian(a, c);
                    for (int c = 0; c < 3; ++c)
                        for (unsigned int m = 0; m < torqueEntries; ++m)
                            values[e++] = (m == 0 ? -1.0 : 1.0) * jacobian(a, 3 + c);
                };
                for (int a = 0; a < 4; ++a)
                {
                    values[e++] = 1.0;
                    for (int c = 0; c < 4; ++c)
                        values[e++] = -dq(a, c);
                    addInputs(dz, a);
                }
                for (int a = 0; a < 3; ++a)
                {
                    values[e++] = 1.0;
                    addInputs(r.dRate, a);
                }
            }
        for (unsigned int s = 0; s < numFree_; ++s)
        {
            const Eigen::Matrix<double, 3, 4> rows = goalRows(s);
            for (unsigned int a = 0; a < 3; ++a)
                for (unsigned int c = 0; c < 4; ++c)
                    values[e++] = rows(a, c);
        }
    }

    void SmoothingProgram::zohHessian(const double *, double objFactor, const double *lambda, double *values)
    {
        // Central differences of the exact gradient of -lq . (q(k) * p(w, M)) - lw . w'(w, M) in
        // (q(k), w(k), M(k)) (10 coordinates; M moved through its first variable), then scattered onto
        // M's variables with their signs: the attitude and rate defects are the only nonlinear rows.
        std::size_t block = 0;
        for (unsigned int k = 0; k < numSteps_; ++k)
            for (unsigned int s = 0; s < numFree_; ++s, ++block)
            {
                const Eigen::Map<const Eigen::Vector4d> lq(lambda + block * 10 + 3);
                const Eigen::Map<const Eigen::Vector3d> lw(lambda + block * 10 + 7);
                const HessianBlock &b = rotationBlocks_[block];
                const auto &expansion = rotationExpansion_[block];
                const auto gradient = [&](Eigen::VectorXd &g)
                {
                    const HeldInputDynamics::Rotation r = rotation(work_.data(), k, s);
                    Eigen::Matrix4d dq, dturn;
                    HeldInputDynamics::compose(Eigen::Map<const Eigen::Vector4d>(work_.data() + var(k, s, 3)),
                                               r.turn, &dq, &dturn);
                    g.head<4>() = -dq.transpose() * lq;
                    g.tail<6>() = -(dturn * r.dTurn).transpose() * lq - r.dRate.transpose() * lw;
                };
                std::vector<double *> coordinates;
                for (const auto &variables : expansion)
                    coordinates.push_back(&work_[b.vars[variables.front().first]]);
                const Eigen::MatrixXd hessian = centralDifferences(coordinates, 10, gradient);
                for (std::size_t a = 0; a < 10; ++a)
                    for (std::size_t c = 0; c < 10; ++c)
                        for (const auto &[ea, sa] : expansion[a])
                            for (const auto &[ec, sc] : expansion[c])
                                if (ea >= ec)
                                    values[b.slots[ea * (ea + 1) / 2 + ec]] +=
                                        0.5 *
                                        (hessian(static_cast<int>(a), static_cast<int>(c)) +
                                         hessian(static_cast<int>(c), static_cast<int>(a))) *
                                        sa * sc;
                if (cost_ == CostType::Quadratic)
                {
                    // dt |M|^2: constant diagonal on M; dt |T|^2 = |v(k+1) - v(k)|^2 / dt on the velocities.
                    for (std::size_t c = 7; c < 10; ++c)
                    {
                        const std::size_t ea = expansion[c].front().first;
                        values[b.slots[ea * (ea + 1) / 2 + ea]] += 2.0 * dt_ * objFactor;
                    }
                    const HessianBlock &v = inputBlocks_[block];
                    for (std::size_t c = 0; c < 3; ++c)
                    {
                        const double w = 2.0 * objFactor / dt_;
                        values[v.slots[c * (c + 1) / 2 + c]] += w;
                        values[v.slots[(c + 3) * (c + 4) / 2 + c + 3]] += w;
                        values[v.slots[(c + 3) * (c + 4) / 2 + c]] -= w;
                    }
                }
            }
    }

    double SmoothingProgram::boxUse(const double *x) const
    {
        double used = 0.0;
        for (unsigned int k = firstFree_; k < numSteps_; ++k)
            for (unsigned int f = 0; f < numFree_; ++f)
            {
                const SpacecraftSample &s = start_.at(k, free_[f]);
                for (unsigned int c = 0; c < 7; ++c)
                {
                    const double box = c < 3 ? positionBox_ : quaternionBox_;
                    const double from = c < 3 ? s.position(c) : s.attitude.coeffs()(c - 3);
                    used = std::max(used, std::abs(x[var(k, f, c)] - from) / box);
                }
            }
        return used;
    }

    bool SmoothingProgram::onBox(const double *x) const
    {
        return boxUse(x) >= 1.0 - 1e-6;
    }

    Trajectory SmoothingProgram::trajectoryAt(const double *x) const
    {
        Trajectory solution = start_;
        for (unsigned int k = 0; k <= numSteps_; ++k)
            for (const unsigned int i : free_)
            {
                SpacecraftSample &sample = solution.at(k, i);
                sample.position = position(x, k, i);
                sample.attitude = toQuaternion(quaternion(x, k, i));
                if (zoh_)
                {
                    const unsigned int s = static_cast<unsigned int>(slot_[i]);
                    sample.velocity = Eigen::Map<const Eigen::Vector3d>(x + var(k, s, velocityColumn));
                    sample.rate = Eigen::Map<const Eigen::Vector3d>(x + var(k, s, rateColumn));
                    sample.force = k < numSteps_ ? forceAt(x, k, s) : Eigen::Vector3d::Zero();
                    sample.torque = k < numSteps_ ? torqueAt(x, k, s) : Eigen::Vector3d::Zero();
                }
            }
        // Zoh: the states become the propagation of the inputs, so the written trajectory is the motion
        // its inputs produce whatever the defects the solver left; the last two steps then absorb the end
        // error those defects add up to (the solver's tolerance), and the check between the points decides.
        solution.rebuild();
        if (const auto *zoh = dynamic_cast<const ZohDynamics *>(&initial_.model()))
            for (const unsigned int i : free_)
                zoh->steerToRest(solution, i, initial_.at(numSteps_, i).position,
                                 initial_.at(numSteps_, i).attitude);
        return solution;
    }
}  // namespace ompl_formation
