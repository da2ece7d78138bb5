#include "ompl_formation/smoothing/SlpSmoother.h"

#include "StepInputs.h"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        /** \a value if it is positive. \throws std::invalid_argument otherwise. */
        double positive(double value, const char *what)
        {
            if (!(value > 0.0))
                throw std::invalid_argument(std::string("SlpSmoother: ") + what + " must be positive");
            return value;
        }

        /** GLPK problem owned by a unique_ptr. */
        struct LpDeleter
        {
            void operator()(glp_prob *lp) const { glp_delete_prob(lp); }
        };
        using LpPtr = std::unique_ptr<glp_prob, LpDeleter>;

        /** LP coefficients below this magnitude are left out (the LP's entries are 1e-4..10). */
        constexpr double droppedCoefficient = 1e-12;

        /** Which constraints depend on any of the active spacecraft. */
        std::vector<const FormationConstraint *> relevantConstraints(
            const std::vector<FormationConstraintPtr> &all, const std::vector<int> &activeIndex)
        {
            std::vector<const FormationConstraint *> out;
            for (const auto &c : all)
            {
                const auto sc = c->spacecraft();
                if (std::any_of(sc.begin(), sc.end(), [&](unsigned int i) { return activeIndex[i] >= 0; }))
                    out.push_back(c.get());
            }
            return out;
        }

        /** Turn of each spacecraft and distance moved between points k and k+1. */
        void stepMotion(const Trajectory &t, unsigned int k, std::vector<double> &translation,
                        std::vector<double> &rotation)
        {
            const unsigned int n = t.numSpacecraft();
            translation.assign(n, 0.0);
            rotation.assign(n, 0.0);
            for (unsigned int i = 0; i < n; ++i)
            {
                translation[i] = (t.at(k + 1, i).position - t.at(k, i).position).norm();
                rotation[i] = t.at(k, i).attitude.angularDistance(t.at(k + 1, i).attitude);
            }
        }

        /** Smallest margin change of a constraint between the points and sub-samples: true when every
            \a constraints' true margin stays >= 0 at \a subSamples sub-samples of every step. Steps where
            the margin at point k exceeds the constraint's stepBound for the whole step are skipped. */
        bool betweenPointsOk(const Trajectory &t, const std::vector<const FormationConstraint *> &constraints,
                             unsigned int subSamples)
        {
            std::vector<double> translation, rotation;
            for (unsigned int k = 0; k < t.numSteps(); ++k)
            {
                const FormationSnapshot snap = t.snapshot(k);
                stepMotion(t, k, translation, rotation);
                for (const FormationConstraint *c : constraints)
                {
                    const double m = c->margin(snap, ConstraintLimit::True);
                    if (m < 0.0)
                        return false;
                    if (m > c->stepBound(snap, translation, rotation))
                        continue;
                    for (unsigned int j = 1; j <= subSamples; ++j)
                        if (c->margin(t.snapshot(k, static_cast<double>(j) / subSamples),
                                      ConstraintLimit::True) < 0.0)
                            return false;
                }
            }
            return true;
        }

        double inputCost(const StepInputs &in, CostType cost, double dt)
        {
            return cost == CostType::L1 ? dt * (in.force.lpNorm<1>() + in.torque.lpNorm<1>())
                                        : dt * (in.force.squaredNorm() + in.torque.squaredNorm());
        }

        StepInputs stepInputs(const Trajectory &t, unsigned int k, unsigned int i)
        {
            const bool last = k + 2 > t.numSteps();
            const unsigned int k2 = last ? k + 1 : k + 2;
            const auto p = [&](unsigned int m) { return t.at(m, i).position; };
            const auto q = [&](unsigned int m) { return Eigen::Vector4d(t.at(m, i).attitude.coeffs()); };
            return StepInputs::compute(t.inertia(i), t.timeStep(), {p(k), p(k + 1), p(k2)},
                                       {q(k), q(k + 1), q(k2)}, last);
        }

        /** One Smoother-Step LP around a trajectory for a set of active spacecraft. */
        class StepLp
        {
          public:
            StepLp(const Trajectory &t, const std::vector<unsigned int> &active,
                   const std::vector<const FormationConstraint *> &constraints, CostType cost,
                   const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                   const std::vector<double> &epsPosition, const std::vector<double> &epsAttitude,
                   bool screening)
                : active_(active), cost_(cost), steps_(t.numSteps())
            {
                const unsigned int n = t.numSpacecraft();
                activeIndex_.assign(n, -1);
                for (std::size_t a = 0; a < active.size(); ++a)
                    activeIndex_[active[a]] = static_cast<int>(a);
                lp_.reset(glp_create_prob());
                glp_set_obj_dir(lp_.get(), GLP_MIN);
                const double dt = t.timeStep();
                const std::size_t free = steps_ - 2;
                numPerturbations_ = active.size() * free * 7;
                const std::size_t slacks = cost == CostType::L1 ? active.size() * steps_ * 6 : 0;
                glp_add_cols(lp_.get(), static_cast<int>(numPerturbations_ + slacks));
                objective_.assign(numPerturbations_ + slacks, 0.0);
                for (std::size_t a = 0; a < active.size(); ++a)
                {
                    const unsigned int i = active[a];
                    for (unsigned int k = 2; k < steps_; ++k)
                    {
                        const SpacecraftSample &s = t.at(k, i);
                        for (int c = 0; c < 3; ++c)
                        {
                            double lo = std::max(-epsPosition[a], lower(c) - s.position(c));
                            double hi = std::min(epsPosition[a], upper(c) - s.position(c));
                            lo = std::min(lo, 0.0);
                            hi = std::max(hi, 0.0);
                            setBounds(column(a, k, c), lo, hi);
                        }
                        for (int c = 0; c < 4; ++c)
                            setBounds(column(a, k, 3 + c), -epsAttitude[a], epsAttitude[a]);
                        // q . dq = 0: |q| stays 1 to first order.
                        const Eigen::Vector4d q = s.attitude.coeffs();
                        const int row = addRow(0.0, true);
                        for (int c = 0; c < 4; ++c)
                            add(row, column(a, k, 3 + c), q(c));
                    }
                    // Inputs of every step: slacks a >= |u + du| (L1) or the linearized cost (quadratic).
                    for (unsigned int k = 0; k < steps_; ++k)
                    {
                        const StepInputs in = stepInputs(t, k, i);
                        activeCost_ += inputCost(in, cost, dt);
                        for (int c = 0; c < 6; ++c)
                        {
                            const double u = c < 3 ? in.force(c) : in.torque(c - 3);
                            // d u / d (local variables): pairs (column, value).
                            terms_.clear();
                            for (unsigned int m = 0; m < in.span; ++m)
                            {
                                if (k + m < 2 || k + m >= steps_)
                                    continue;  // fixed point
                                if (c < 3)
                                    terms_.emplace_back(column(a, k + m, c), in.forceCoeff[m]);
                                else
                                    for (int e = 0; e < 4; ++e)
                                        terms_.emplace_back(column(a, k + m, 3 + e),
                                                            in.torqueJac[m](c - 3, e));
                            }
                            if (cost == CostType::L1)
                            {
                                const std::size_t sl = numPerturbations_ + (a * steps_ + k) * 6 + c;
                                glp_set_col_bnds(lp_.get(), static_cast<int>(sl + 1), GLP_LO, 0.0, 0.0);
                                objective_[sl] = dt;
                                // a - du >= u and a + du >= -u.
                                for (const double sign : {-1.0, 1.0})
                                {
                                    const int row = addRow(sign < 0.0 ? u : -u, false);
                                    add(row, sl, 1.0);
                                    for (const auto &[col, v] : terms_)
                                        add(row, col, sign * v);
                                }
                            }
                            else
                                for (const auto &[col, v] : terms_)
                                    objective_[col] += dt * 2.0 * u * v;
                        }
                    }
                }
                // Linearized path constraints at the free points (Eq. 2.29), screened.
                std::vector<double> translation(n, 0.0), rotation(n, 0.0);
                for (std::size_t a = 0; a < active.size(); ++a)
                {
                    translation[active[a]] = std::sqrt(3.0) * epsPosition[a];
                    // |dq|_2 <= 2 eps; the normalized attitude turns by at most 2 asin(|dq|_2) (x2 margin).
                    rotation[active[a]] = 4.0 * std::asin(std::min(1.0, 2.0 * epsAttitude[a]));
                }
                std::vector<GradientEntry> gradient;
                for (unsigned int k = 2; k < steps_; ++k)
                {
                    const FormationSnapshot snap = t.snapshot(k);
                    for (const FormationConstraint *con : constraints)
                    {
                        const double margin = con->margin(snap, ConstraintLimit::Safe);
                        if (screening && margin > con->stepBound(snap, translation, rotation))
                            continue;
                        gradient.clear();
                        con->gradient(snap, AttitudeCoordinates::Quaternion, gradient, 0);
                        const int row = addRow(margin >= 0.0 ? -margin : 0.0, false);
                        for (const GradientEntry &g : gradient)
                        {
                            const int a = activeIndex_[g.index / 7];
                            if (a >= 0 && g.value != 0.0)
                                add(row,
                                    column(static_cast<std::size_t>(a), k, static_cast<int>(g.index % 7)),
                                    g.value);
                        }
                        ++pathRows_;
                    }
                }
                for (std::size_t j = 0; j < objective_.size(); ++j)
                    glp_set_obj_coef(lp_.get(), static_cast<int>(j + 1), objective_[j]);
                glp_load_matrix(lp_.get(), static_cast<int>(ar_.size() - 1), ia_.data(), ja_.data(),
                                ar_.data());
            }

            /** Solves; false if GLPK finds no optimum. */
            bool solve(SlpSmoother::LpMethod method)
            {
                glp_scale_prob(lp_.get(), GLP_SF_AUTO);
                if (method == SlpSmoother::LpMethod::Simplex)
                {
                    glp_smcp parm;
                    glp_init_smcp(&parm);
                    parm.msg_lev = GLP_MSG_OFF;
                    parm.meth = GLP_DUALP;
                    if (glp_simplex(lp_.get(), &parm) != 0 || glp_get_status(lp_.get()) != GLP_OPT)
                        return false;
                    objectiveValue_ = glp_get_obj_val(lp_.get());
                    solution_.resize(objective_.size());
                    for (std::size_t j = 0; j < solution_.size(); ++j)
                        solution_[j] = glp_get_col_prim(lp_.get(), static_cast<int>(j + 1));
                }
                else
                {
                    glp_iptcp parm;
                    glp_init_iptcp(&parm);
                    parm.msg_lev = GLP_MSG_OFF;
                    if (glp_interior(lp_.get(), &parm) != 0 || glp_ipt_status(lp_.get()) != GLP_OPT)
                        return false;
                    objectiveValue_ = glp_ipt_obj_val(lp_.get());
                    solution_.resize(objective_.size());
                    for (std::size_t j = 0; j < solution_.size(); ++j)
                        solution_[j] = glp_ipt_col_prim(lp_.get(), static_cast<int>(j + 1));
                }
                return true;
            }

            /** The cost of the active spacecraft predicted by the LP after the step. */
            double predictedCost() const
            {
                if (cost_ == CostType::L1)
                    return objectiveValue_;
                return activeCost_ + objectiveValue_;
            }
            /** The cost of the active spacecraft before the step. */
            double activeCost() const { return activeCost_; }
            std::size_t pathRows() const { return pathRows_; }

            /** Applies the step to \a out (same layout as the linearization point): Smoother-Step line 3.
                Returns the largest |dr_c| / eps and |dq_c| / eps (how much of the trust region was used). */
            double apply(Trajectory &out, const std::vector<double> &epsPosition,
                         const std::vector<double> &epsAttitude) const
            {
                double used = 0.0;
                for (std::size_t a = 0; a < active_.size(); ++a)
                    for (unsigned int k = 2; k < steps_; ++k)
                    {
                        SpacecraftSample &s = out.at(k, active_[a]);
                        for (int c = 0; c < 3; ++c)
                        {
                            const double d = solution_[column(a, k, c)];
                            s.position(c) += d;
                            used = std::max(used, std::abs(d) / epsPosition[a]);
                        }
                        for (int c = 0; c < 4; ++c)
                        {
                            const double d = solution_[column(a, k, 3 + c)];
                            s.attitude.coeffs()(c) += d;
                            used = std::max(used, std::abs(d) / epsAttitude[a]);
                        }
                    }
                return used;
            }

          private:
            std::size_t column(std::size_t a, unsigned int k, int c) const
            {
                return (a * (steps_ - 2) + (k - 2)) * 7 + static_cast<std::size_t>(c);
            }
            void setBounds(std::size_t col, double lo, double hi)
            {
                glp_set_col_bnds(lp_.get(), static_cast<int>(col + 1), lo < hi ? GLP_DB : GLP_FX, lo, hi);
            }
            int addRow(double bound, bool equality)
            {
                const int row = glp_add_rows(lp_.get(), 1);
                glp_set_row_bnds(lp_.get(), row, equality ? GLP_FX : GLP_LO, bound, bound);
                return row;
            }
            void add(int row, std::size_t col, double value)
            {
                // Round-off of the quaternion algebra (torque Jacobian entries of 1e-18 where the exact
                // value is 0) would make GLPK's geometric-mean scaling shrink rows and columns so far
                // that its feasibility tolerance accepts violations of half the trust region: the
                // "optimum" then cost more than the step dx = 0 (star_rotation_8).
                if (std::abs(value) < droppedCoefficient)
                    return;
                ia_.push_back(row);
                ja_.push_back(static_cast<int>(col + 1));
                ar_.push_back(value);
            }

            std::vector<unsigned int> active_;
            std::vector<int> activeIndex_;
            CostType cost_;
            unsigned int steps_;
            std::size_t numPerturbations_{0};
            LpPtr lp_;
            // GLPK's triplets are 1-based: element 0 unused.
            std::vector<int> ia_{0}, ja_{0};
            std::vector<double> ar_{0.0};
            std::vector<double> objective_, solution_;
            std::vector<std::pair<std::size_t, double>> terms_;
            double activeCost_{0.0}, objectiveValue_{0.0};
            std::size_t pathRows_{0};
        };

        /** Safe margins at the free points of \a constraints, in order. */
        std::vector<double> pointMargins(const Trajectory &t,
                                         const std::vector<const FormationConstraint *> &cs)
        {
            std::vector<double> out;
            for (unsigned int k = 2; k < t.numSteps(); ++k)
            {
                const FormationSnapshot snap = t.snapshot(k);
                for (const FormationConstraint *c : cs)
                    out.push_back(c->margin(snap, ConstraintLimit::Safe));
            }
            return out;
        }
    }  // namespace

    SlpSmoother::SlpSmoother(const FormationSetup &setup) : Smoother(setup)
    {
        glp_term_out(GLP_OFF);
    }

    void SlpSmoother::setMaxIterations(int iterations)
    {
        maxIterations_ = static_cast<int>(positive(iterations, "the iteration limit"));
    }

    void SlpSmoother::setTrustRegion(double epsilon)
    {
        trustRegion_ = positive(epsilon, "the trust region");
    }

    void SlpSmoother::setAttitudeTrustRegion(double epsilon)
    {
        attitudeTrustRegion_ = positive(epsilon, "the attitude trust region");
    }

    void SlpSmoother::setMinTrustRegion(double fraction)
    {
        minTrustRegion_ = positive(fraction, "the minimum trust region");
    }

    void SlpSmoother::setTolerance(double tolerance)
    {
        tolerance_ = positive(tolerance, "the tolerance");
    }

    void SlpSmoother::setTimeLimit(double seconds)
    {
        timeLimit_ = positive(seconds, "the time limit");
    }

    Smoother::Candidate SlpSmoother::optimize(const Trajectory &initial)
    {
        if (initial.model().type() != Scenario::Dynamics::Euler)
            throw std::invalid_argument(
                "SlpSmoother: its LPs linearize the seed's Euler map (Eqs. 2.19-2.25); "
                "this trajectory's dynamics model is " +
                initial.model().name() + " (use dynamics: euler, or IpoptSmoother)");
        const auto begin = std::chrono::steady_clock::now();
        const unsigned int n = initial.numSpacecraft();
        const CostType cost = getCostType();
        const unsigned int subSamples = getVerifier().getSubSamples();
        lpCount_ = 0;
        Trajectory x = initial;
        for (unsigned int i = 0; i < n; ++i)
        {
            // Rest at the start: r(1) = r(0), q(1) = q(0).
            x.at(1, i).position = x.at(0, i).position;
            x.at(1, i).attitude = x.at(0, i).attitude;
        }
        x.rebuild();
        if (x.numSteps() < 3)
            return {x, "slp: nothing to optimize (K < 3)", 0};

        // The groups of spacecraft solved together, each with its own trust region.
        std::vector<std::vector<unsigned int>> groups;
        if (decomposition_ == Decomposition::Joint)
        {
            groups.emplace_back();
            for (unsigned int i = 0; i < n; ++i)
                groups.back().push_back(i);
        }
        else
            for (unsigned int i = 0; i < n; ++i)
                groups.push_back({i});
        std::vector<std::vector<double>> epsP, epsQ;
        for (const auto &g : groups)
        {
            epsP.emplace_back(g.size(), trustRegion_);
            epsQ.emplace_back(g.size(), attitudeTrustRegion_);
        }
        std::vector<std::vector<const FormationConstraint *>> relevant;
        for (const auto &g : groups)
        {
            std::vector<int> index(n, -1);
            for (std::size_t a = 0; a < g.size(); ++a)
                index[g[a]] = static_cast<int>(a);
            relevant.push_back(relevantConstraints(constraints(), index));
        }

        // Fraction of a constraint's safety gap by which a repaired point may undercut the safe margin.
        constexpr double acceptedViolation = 0.5;
        double current = SmoothingCost::evaluate(x, cost);
        const auto elapsed = [&]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        const auto report = [&](int iteration)
        {
            if (!getProgressCallback())
                return;
            double worst = 0.0;
            for (const auto &c : constraints())
                for (unsigned int k = 2; k < x.numSteps(); ++k)
                    worst = std::max(worst, -c->margin(x.snapshot(k), ConstraintLimit::Safe));
            getProgressCallback()(iteration, current, worst);
        };
        report(0);
        std::string status = "slp: iteration limit";
        int iteration = 0;
        while (iteration < maxIterations_)
        {
            if (elapsed() > timeLimit_)
            {
                status = "slp: time limit";
                break;
            }
            ++iteration;
            const double sweepStart = current;
            bool rejected = false;
            for (std::size_t g = 0; g < groups.size(); ++g)
            {
                const double floor = minTrustRegion_;
                if (epsP[g][0] < floor * trustRegion_ && epsQ[g][0] < floor * attitudeTrustRegion_)
                    continue;
                StepLp lp(x, groups[g], relevant[g], cost, lowerBound(), upperBound(), epsP[g], epsQ[g],
                          screening_);
                ++lpCount_;
                bool accept = false;
                double used = 0.0, ratio = 0.0;
                if (lp.solve(method_))
                {
                    const double predicted = lp.activeCost() - lp.predictedCost();
                    if (predicted > 1e-12 * std::max(1.0, current))
                    {
                        Trajectory trial = x;
                        used = lp.apply(trial, epsP[g], epsQ[g]);
                        trial.rebuild();  // Smoother-Step lines 4-6
                        const double trialCost = SmoothingCost::evaluate(trial, cost);
                        ratio = (current - trialCost) / predicted;
                        if (trialCost < current)
                        {
                            const std::vector<double> before = pointMargins(x, relevant[g]);
                            const std::vector<double> after = pointMargins(trial, relevant[g]);
                            bool pointsOk = true;
                            // The LP makes active constraints exactly 0 to first order; the repaired
                            // point may miss by second-order terms. Accept down to -acceptedViolation
                            // of the safety gap (the true margin stays positive), never worse below.
                            const std::size_t nc = relevant[g].size();
                            for (std::size_t j = 0; j < before.size() && pointsOk; ++j)
                            {
                                const double allowed = -acceptedViolation * relevant[g][j % nc]->safetyGap();
                                pointsOk = after[j] >= std::min(before[j], allowed) - 1e-12;
                            }
                            if (pointsOk && betweenPointsOk(trial, relevant[g], subSamples))
                            {
                                accept = true;
                                x = std::move(trial);
                                current = trialCost;
                            }
                        }
                    }
                    else
                        ratio = 1.0;  // converged for this group: no change, no rejection
                    if (predicted <= 1e-12 * std::max(1.0, current))
                        continue;
                }
                if (!adaptive_)
                    continue;
                if (!accept)
                {
                    rejected = true;
                    for (double &e : epsP[g])
                        e *= 0.5;
                    for (double &e : epsQ[g])
                        e *= 0.5;
                }
                else if (ratio > 0.75 && used > 0.99)
                {
                    for (double &e : epsP[g])
                        e = std::min(2.0 * e, 16.0 * trustRegion_);
                    for (double &e : epsQ[g])
                        e = std::min(2.0 * e, 16.0 * attitudeTrustRegion_);
                }
                else if (ratio < 0.25)
                {
                    for (double &e : epsP[g])
                        e *= 0.5;
                    for (double &e : epsQ[g])
                        e *= 0.5;
                }
            }
            report(iteration);
            bool allSmall = true;
            for (std::size_t g = 0; g < groups.size(); ++g)
                allSmall = allSmall && epsP[g][0] < minTrustRegion_ * trustRegion_ &&
                           epsQ[g][0] < minTrustRegion_ * attitudeTrustRegion_;
            if (allSmall)
            {
                status = "slp: trust region below minimum";
                break;
            }
            if (!rejected && sweepStart - current <= tolerance_ * std::abs(sweepStart))
            {
                status = "slp: converged";
                break;
            }
        }
        return {x, status, iteration,
                status == "slp: converged" || status == "slp: trust region below minimum"};
    }
}  // namespace ompl_formation
