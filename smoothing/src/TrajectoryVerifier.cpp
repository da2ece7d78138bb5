#include "ompl_formation/smoothing/TrajectoryVerifier.h"

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        FormationSnapshot endConfiguration(const FormationSetup &setup, bool goal)
        {
            ompl::base::ScopedState<> state(setup.getStateSpace());
            setup.configuration(goal, state.get());
            FormationSnapshot snap;
            snap.assign(*setup.getFormationSpace(), state.get());
            return snap;
        }

        /** Keeps the largest value seen and what it was. */
        struct Worst
        {
            double value{0.0};
            std::string what;
            void offer(double v, const char *equation, unsigned int i, unsigned int k)
            {
                if (v > value || std::isnan(v))
                {
                    value = std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
                    what = std::string(equation) + " sc " + std::to_string(i) + " step " + std::to_string(k);
                }
            }
            void offer(double v, const std::string &equation, unsigned int i, unsigned int k)
            {
                offer(v, equation.c_str(), i, k);
            }
        };

        /** Excursion of \a r outside [lower, upper], 0 inside. */
        double excursion(const Eigen::Vector3d &r, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper)
        {
            return std::max((lower - r).cwiseMax(0.0).maxCoeff(), (r - upper).cwiseMax(0.0).maxCoeff());
        }

        /** \a v, with NaN (an undefined margin or bound) as -infinity: it proves nothing. */
        double orNegativeInfinity(double v)
        {
            return std::isnan(v) ? -std::numeric_limits<double>::infinity() : v;
        }

        /** Sets the spacecraft \a spacecraft of \a snapshot to their configurations at the middle of the
            fractions [s0, s1] of step \a k, and their entries of \a translation and \a rotation to the
            model's bounds of their motion over it (DynamicsModel::motionBound()). */
        void configureInterval(const Trajectory &trajectory, unsigned int k, double s0, double s1,
                               const std::vector<unsigned int> &spacecraft, FormationSnapshot &snapshot,
                               std::vector<double> &translation, std::vector<double> &rotation)
        {
            const DynamicsModel &model = trajectory.model();
            const double dt = trajectory.timeStep();
            for (const unsigned int i : spacecraft)
            {
                const SpacecraftSample &from = trajectory.at(k, i), &to = trajectory.at(k + 1, i);
                Eigen::Vector3d r;
                Eigen::Quaterniond q;
                model.between(trajectory.inertia(i), from, to, dt, 0.5 * (s0 + s1), r, q);
                snapshot.set(i, r, q);
                model.motionBound(trajectory.inertia(i), from, to, dt, s0, s1, translation[i], rotation[i]);
            }
        }

        /** The certified margin of one step of a trajectory: the interval's middle configuration and the
            model's motion bounds around it go into FormationConstraint::stepBound(), and intervals whose
            bound does not settle the question are bisected (branch and bound on the minimum margin). */
        class StepCertifier
        {
          public:
            StepCertifier(const Trajectory &trajectory, const CertificationLimits &limits)
                : trajectory_(trajectory),
                  limits_(limits),
                  translation_(trajectory.numSpacecraft(), 0.0),
                  rotation_(trajectory.numSpacecraft(), 0.0)
            {
                // Entries of spacecraft a constraint does not involve are never read by it, so one
                // scratch configuration serves every interval: only the involved ones are set.
                scratch_.resize(trajectory.numSpacecraft());
            }

            /** What refine() found on one step and constraint. */
            struct Outcome
            {
                /** Smallest lower bound of the leaves, and the fraction of the step of that leaf's middle. */
                double bound{std::numeric_limits<double>::infinity()};
                double fraction{0.5};
                /** Smallest margin evaluated, and the fraction of the step where. */
                double witnessed{std::numeric_limits<double>::infinity()};
                double witnessFraction{0.5};
                bool incomplete{false};
                std::size_t evaluations{0};
            };

            /** Certifies \a constraint (of spacecraft \a involved) over step \a k, the whole step
                already evaluated: margin \a margin at its middle and lower bound \a bound. */
            Outcome refine(const FormationConstraint &constraint, const std::vector<unsigned int> &involved,
                           unsigned int k, double margin, double bound)
            {
                Outcome out;
                out.evaluations = 1;
                witness(out, margin, 0.5);
                if (settled(bound))
                {
                    out.bound = bound;
                    return out;
                }
                stack_.clear();
                stack_.push_back({0.5, 1.0, 1});
                stack_.push_back({0.0, 0.5, 1});
                while (!stack_.empty())
                {
                    const Piece piece = stack_.back();
                    stack_.pop_back();
                    const double middle = 0.5 * (piece.s0 + piece.s1);
                    configureInterval(trajectory_, k, piece.s0, piece.s1, involved, scratch_, translation_,
                                      rotation_);
                    const double m = constraint.margin(scratch_, ConstraintLimit::True);
                    const double b =
                        orNegativeInfinity(m - constraint.stepBound(scratch_, translation_, rotation_));
                    ++out.evaluations;
                    witness(out, m, middle);
                    bool leaf = settled(b);
                    // Past the limits the piece is closed with the bound it has (still a valid bound, if
                    // a negative one); the stack of a depth-first bisection holds at most maxDepth pieces,
                    // so closing them costs little.
                    if (!leaf && (piece.depth >= limits_.maxDepth || out.evaluations >= limits_.budget))
                    {
                        leaf = true;
                        out.incomplete = true;
                    }
                    if (leaf)
                    {
                        if (b < out.bound)
                        {
                            out.bound = b;
                            out.fraction = middle;
                        }
                        continue;
                    }
                    stack_.push_back({middle, piece.s1, piece.depth + 1});
                    stack_.push_back({piece.s0, middle, piece.depth + 1});
                }
                // A violation found and bounded to the tolerance is a result, not a failure to decide.
                if (out.incomplete && settled(out.bound))
                    out.incomplete = false;
                return out;
            }

            /** Forgets the violations found so far, so that the next refine() proves or refutes its
                constraint on its own (TrajectoryVerifier::certifiedMargins()). */
            void forgetViolations() { worst_ = std::numeric_limits<double>::infinity(); }

          private:
            /** Records the margin \a m evaluated at fraction \a s (NaN counts as -infinity). */
            void witness(Outcome &out, double m, double s)
            {
                m = orNegativeInfinity(m);
                if (m < out.witnessed)
                {
                    out.witnessed = m;
                    out.witnessFraction = s;
                }
                worst_ = std::min(worst_, m);
            }

            /** A piece needs no more bisection when its bound proves the constraint on it, or, once a
                violating instant is known (of any constraint, at any step so far), when the bound is
                within the tolerance of that violation: the result is the minimum over everything, and
                this piece cannot lower it by more than the tolerance. This keeps infeasible
                trajectories cheap: every other violated pair stops as soon as it is no worse. */
            bool settled(double bound) const
            {
                return bound >= (worst_ < 0.0 ? worst_ - limits_.tolerance : 0.0);
            }

            struct Piece
            {
                double s0, s1;
                unsigned int depth;
            };

            const Trajectory &trajectory_;
            const CertificationLimits &limits_;
            FormationSnapshot scratch_;
            std::vector<double> translation_, rotation_;
            std::vector<Piece> stack_;
            /** Smallest margin evaluated so far over all steps and constraints. */
            double worst_{std::numeric_limits<double>::infinity()};
        };
    }  // namespace

    TrajectoryVerifier::TrajectoryVerifier(const FormationSetup &setup)
        : TrajectoryVerifier(setup.getConstraintModel()->getConstraints(), endConfiguration(setup, false),
                             endConfiguration(setup, true), setup.getScenario().lowerBound,
                             setup.getScenario().upperBound)
    {
    }

    TrajectoryVerifier::TrajectoryVerifier(std::vector<FormationConstraintPtr> constraints,
                                           FormationSnapshot start, FormationSnapshot goal,
                                           Eigen::Vector3d lower, Eigen::Vector3d upper)
        : constraints_(std::move(constraints)),
          start_(std::move(start)),
          goal_(std::move(goal)),
          lower_(std::move(lower)),
          upper_(std::move(upper))
    {
        if (start_.position.size() != goal_.position.size())
            throw std::invalid_argument("TrajectoryVerifier: start and goal differ in spacecraft count");
    }

    void TrajectoryVerifier::setCertificationLimits(const CertificationLimits &limits)
    {
        if (!(limits.tolerance > 0.0) || !std::isfinite(limits.tolerance))
            throw std::invalid_argument("TrajectoryVerifier: the certification tolerance must be positive");
        limits_ = limits;
    }

    void TrajectoryVerifier::setSubSamples(unsigned int n)
    {
        if (n < 1)
            throw std::invalid_argument("TrajectoryVerifier: at least one sample per step is needed");
        subSamples_ = n;
    }

    void TrajectoryVerifier::certify(const Trajectory &trajectory, TrajectoryVerification &result) const
    {
        const unsigned int n = trajectory.numSpacecraft(), last = trajectory.numSteps();
        const double dt = trajectory.timeStep();
        result.minMarginCertified = std::numeric_limits<double>::infinity();
        result.minMarginWitnessed = std::numeric_limits<double>::infinity();
        if (constraints_.empty())
            return;
        std::vector<std::vector<unsigned int>> involved;
        involved.reserve(constraints_.size());
        for (const auto &c : constraints_)
            involved.push_back(c->spacecraft());

        // The whole step first, one middle configuration and one motion bound per spacecraft shared by
        // all constraints: most pairs are far apart and are proven by this one evaluation.
        FormationSnapshot middle;
        middle.resize(n);
        std::vector<double> translation(n, 0.0), rotation(n, 0.0);
        std::vector<unsigned int> everyone(n);
        for (unsigned int i = 0; i < n; ++i)
            everyone[i] = i;
        StepCertifier certifier(trajectory, limits_);
        for (unsigned int k = 0; k < last; ++k)
        {
            configureInterval(trajectory, k, 0.0, 1.0, everyone, middle, translation, rotation);
            for (std::size_t c = 0; c < constraints_.size(); ++c)
            {
                const FormationConstraint &constraint = *constraints_[c];
                const double m = constraint.margin(middle, ConstraintLimit::True);
                const double bound = m - constraint.stepBound(middle, translation, rotation);
                const StepCertifier::Outcome out = certifier.refine(
                    constraint, involved[c], k, orNegativeInfinity(m), orNegativeInfinity(bound));
                result.certificationEvaluations += out.evaluations;
                if (out.incomplete)
                    ++result.certificationIncomplete;
                result.minMarginWitnessed = std::min(result.minMarginWitnessed, out.witnessed);
                if (out.bound < result.minMarginCertified)
                {
                    result.minMarginCertified = out.bound;
                    result.certifiedWorstConstraint = constraint.name();
                    // A violation is reported where it was found, a proven bound at its interval's middle.
                    result.certifiedWorstTime =
                        (k + (out.witnessed < 0.0 ? out.witnessFraction : out.fraction)) * dt;
                }
            }
        }
    }

    double TrajectoryVerifier::boundsExcursion(const Trajectory &trajectory, unsigned int i) const
    {
        const unsigned int last = trajectory.numSteps();
        const DynamicsModel &model = trajectory.model();
        double worst = 0.0;
        for (unsigned int k = 0; k <= last; ++k)
            worst = std::max(worst, excursion(trajectory.at(k, i).position, lower_, upper_));
        if (model.type() == Scenario::Dynamics::Euler)
            return worst;
        // Between the points: under zoh a coordinate is r + v t + 1/2 T t^2, whose extreme inside the
        // step is at its vertex t = -v / T; under euler it is linear, so the points (and the propagated
        // ends, in verify()) hold the extremes.
        for (unsigned int k = 0; k < last; ++k)
        {
            const SpacecraftSample &a = trajectory.at(k, i), &b = trajectory.at(k + 1, i);
            for (int c = 0; c < 3; ++c)
            {
                if (a.force(c) == 0.0)
                    continue;
                const double s = -a.velocity(c) / (a.force(c) * trajectory.timeStep());
                if (!(s > 0.0 && s < 1.0))
                    continue;
                Eigen::Vector3d r;
                Eigen::Quaterniond q;
                model.between(trajectory.inertia(i), a, b, trajectory.timeStep(), s, r, q);
                worst = std::max(worst, excursion(r, lower_, upper_));
            }
        }
        return worst;
    }

    std::vector<double> TrajectoryVerifier::certifiedMargins(
        const Trajectory &trajectory, const std::vector<const FormationConstraint *> &constraints) const
    {
        const unsigned int n = trajectory.numSpacecraft();
        std::vector<double> bounds(constraints.size(), std::numeric_limits<double>::infinity());
        if (constraints.empty())
            return bounds;
        std::vector<std::vector<unsigned int>> involved;
        std::vector<unsigned int> spacecraft;
        std::vector<char> used(n, 0);
        for (const FormationConstraint *c : constraints)
        {
            involved.push_back(c->spacecraft());
            for (const unsigned int i : involved.back())
                used[i] = 1;
        }
        for (unsigned int i = 0; i < n; ++i)
            if (used[i])
                spacecraft.push_back(i);
        FormationSnapshot middle;
        middle.resize(n);
        std::vector<double> translation(n, 0.0), rotation(n, 0.0);
        StepCertifier certifier(trajectory, limits_);
        for (unsigned int k = 0; k < trajectory.numSteps(); ++k)
        {
            configureInterval(trajectory, k, 0.0, 1.0, spacecraft, middle, translation, rotation);
            for (std::size_t c = 0; c < constraints.size(); ++c)
            {
                // A violation is settled: the bound of a refuted constraint is not refined further.
                if (bounds[c] < 0.0)
                    continue;
                const double m = constraints[c]->margin(middle, ConstraintLimit::True);
                const double bound = m - constraints[c]->stepBound(middle, translation, rotation);
                certifier.forgetViolations();
                bounds[c] = std::min(bounds[c], certifier
                                                    .refine(*constraints[c], involved[c], k,
                                                            orNegativeInfinity(m), orNegativeInfinity(bound))
                                                    .bound);
            }
        }
        return bounds;
    }

    TrajectoryVerification TrajectoryVerifier::verify(const Trajectory &trajectory) const
    {
        const unsigned int n = trajectory.numSpacecraft(), last = trajectory.numSteps();
        if (n != start_.position.size())
            throw std::invalid_argument("TrajectoryVerifier::verify: the trajectory has " +
                                        std::to_string(n) + " spacecraft, the problem " +
                                        std::to_string(start_.position.size()));
        const double dt = trajectory.timeStep();
        TrajectoryVerification result;

        result.minMarginFine = std::numeric_limits<double>::infinity();
        for (unsigned int k = 0; k <= last; ++k)
            for (unsigned int j = 0; j < (k < last ? subSamples_ : 1u); ++j)
            {
                const double s = static_cast<double>(j) / subSamples_;
                const FormationSnapshot snap = trajectory.snapshot(k, s);
                for (const auto &c : constraints_)
                {
                    const double m = c->margin(snap, ConstraintLimit::True);
                    if (m < result.minMarginFine || std::isnan(m))
                    {
                        result.minMarginFine = std::isnan(m) ? -std::numeric_limits<double>::infinity() : m;
                        result.worstConstraint = c->name();
                        result.worstTime = (k + s) * dt;
                    }
                }
            }

        certify(trajectory, result);

        Worst dynamics, boundary, bounds;
        const DynamicsModel &model = trajectory.model();
        const bool euler = model.type() == Scenario::Dynamics::Euler;
        const std::string name = model.name() + " step ";
        for (unsigned int i = 0; i < n; ++i)
        {
            const Eigen::Matrix3d &inertia = trajectory.inertia(i);
            for (unsigned int k = 0; k < last; ++k)
            {
                const SpacecraftSample &a = trajectory.at(k, i), &b = trajectory.at(k + 1, i);
                SpacecraftSample next = a;
                model.step(inertia, a, dt, next);
                dynamics.offer((b.position - next.position).norm(), name + "(position)", i, k);
                // The step's end as the model propagates it is in the box check too: it differs from the
                // written point by the dynamics residual.
                bounds.offer(excursion(next.position, lower_, upper_), "bounds", i, k);
                dynamics.offer((b.velocity - next.velocity).norm(), name + "(velocity)", i, k);
                dynamics.offer((b.rate - next.rate).norm(), name + "(rate)", i, k);
                double attitudeError = 0.0;
                if (euler)
                {
                    // EulerDynamics::step() normalizes Eq. 2.21; the first-order map itself has the
                    // component |q(k)|^2 along q(k) (its increment is orthogonal to q(k)), which
                    // recovers it. Only the part orthogonal to q(k) is an error (see the field's doc).
                    const Eigen::Vector4d qa = a.attitude.coeffs(), qb = b.attitude.coeffs(),
                                          p = next.attitude.coeffs();
                    const double along = p.dot(qa);
                    const Eigen::Vector4d mismatch = qb - (along > 0.0 ? qa.squaredNorm() / along : 1.0) * p;
                    attitudeError = (mismatch - mismatch.dot(qa) / qa.squaredNorm() * qa).norm();
                }
                else
                    attitudeError = b.attitude.angularDistance(next.attitude);
                dynamics.offer(attitudeError, name + "(attitude)", i, k);
                result.maxStepRotation =
                    std::max(result.maxStepRotation, a.attitude.angularDistance(b.attitude));
            }
            const SpacecraftSample &first = trajectory.at(0, i), &end = trajectory.at(last, i);
            boundary.offer((first.position - start_.position[i]).norm(), "start position", i, 0);
            boundary.offer(first.attitude.angularDistance(start_.attitude[i]), "start attitude", i, 0);
            boundary.offer((end.position - goal_.position[i]).norm(), "goal position", i, last);
            boundary.offer(end.attitude.angularDistance(goal_.attitude[i]), "goal attitude", i, last);
            boundary.offer(std::max(first.velocity.norm(), first.rate.norm()), "rest at start", i, 0);
            boundary.offer(std::max(end.velocity.norm(), end.rate.norm()), "rest at goal", i, last);
            bounds.offer(boundsExcursion(trajectory, i), "bounds", i, last);
        }
        result.maxDynamicsResidual = dynamics.value;
        result.worstResidual = dynamics.what;
        result.maxBoundaryError = boundary.value;
        result.maxBoundsViolation = bounds.value;
        return result;
    }
}  // namespace ompl_formation
