#include "ompl_formation/smoothing/ScpSmoother.h"

#include "ompl_formation/smoothing/InteriorPointQp.h"
#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/ZohDynamics.h"
#include "ompl_formation/spaces/CollisionConstraint.h"
#include "ompl_formation/spaces/SpatialGrid.h"

#include "ParallelFor.h"
#include "PositiveSetting.h"
#include "ScpSubproblem.h"
#include "SpacecraftBlocks.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>

namespace ompl_formation
{
    namespace
    {
        /** \a value if it is positive. \throws std::invalid_argument otherwise. */
        double positive(double value, const char *what)
        {
            return positiveSetting(value, "ScpSmoother", what);
        }

        /** The three control points of the parabola of step \a k of spacecraft \a i. */
        std::array<Eigen::Vector3d, 3> controlPoints(const Trajectory &t, unsigned int k, unsigned int i)
        {
            const SpacecraftSample &a = t.at(k, i);
            return {a.position, a.position + 0.5 * t.timeStep() * a.velocity, t.at(k + 1, i).position};
        }

        /** The point at fraction \a s of the quadratic Bezier curve of control points \a p. */
        Eigen::Vector3d bezier(const std::array<Eigen::Vector3d, 3> &p, double s)
        {
            return (1.0 - s) * (1.0 - s) * p[0] + 2.0 * s * (1.0 - s) * p[1] + s * s * p[2];
        }

        /** The unit direction of the relative curve of control points \a d at its closest approach to
            0 (sampled, then refined by ternary search; any unit vector gives a valid half-space, the
            closest approach gives the least conservative one). Zero if the curve passes through 0. */
        Eigen::Vector3d separatingDirection(const std::array<Eigen::Vector3d, 3> &d)
        {
            constexpr int samples = 8;
            double best = std::numeric_limits<double>::infinity(), bestS = 0.0;
            for (int j = 0; j <= samples; ++j)
            {
                const double s = static_cast<double>(j) / samples, value = bezier(d, s).squaredNorm();
                if (value < best)
                {
                    best = value;
                    bestS = s;
                }
            }
            double lo = std::max(0.0, bestS - 1.0 / samples), hi = std::min(1.0, bestS + 1.0 / samples);
            for (int iteration = 0; iteration < 30; ++iteration)
            {
                const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
                if (bezier(d, a).squaredNorm() < bezier(d, b).squaredNorm())
                    hi = b;
                else
                    lo = a;
            }
            const Eigen::Vector3d closest = bezier(d, 0.5 * (lo + hi));
            const double norm = closest.norm();
            return norm > 1e-12 ? Eigen::Vector3d(closest / norm) : Eigen::Vector3d::Zero();
        }

        /** A collision constraint's pair and safe radius. */
        struct Pair
        {
            unsigned int i, j;
            double radius;
        };

        /** Copies spacecraft \a i's samples of \a from into \a to. */
        void copySpacecraft(const Trajectory &from, unsigned int i, Trajectory &to)
        {
            for (unsigned int k = 0; k <= from.numSteps(); ++k)
                to.at(k, i) = from.at(k, i);
        }

        /** Propagates spacecraft \a i of \a t from its first state under its inputs. */
        void propagate(Trajectory &t, unsigned int i)
        {
            for (unsigned int k = 0; k < t.numSteps(); ++k)
                t.model().step(t.inertia(i), t.at(k, i), t.timeStep(), t.at(k + 1, i));
        }
    }  // namespace

    ScpSmoother::ScpSmoother(const FormationSetup &setup) : Smoother(setup) {}

    void ScpSmoother::setMaxIterations(int iterations)
    {
        maxIterations_ = static_cast<int>(positive(iterations, "the iteration limit"));
    }

    void ScpSmoother::setTrustRegion(double epsilon)
    {
        trustRegion_ = positive(epsilon, "the trust region");
    }

    void ScpSmoother::setAttitudeTrustRegion(double epsilon)
    {
        attitudeTrustRegion_ = positive(epsilon, "the attitude trust region");
    }

    void ScpSmoother::setMinTrustRegion(double fraction)
    {
        minTrustRegion_ = positive(fraction, "the minimum trust region");
    }

    void ScpSmoother::setTolerance(double tolerance)
    {
        tolerance_ = positive(tolerance, "the tolerance");
    }

    void ScpSmoother::setTimeLimit(double seconds)
    {
        timeLimit_ = positive(seconds, "the time limit");
    }

    Smoother::Candidate ScpSmoother::optimize(const Trajectory &initial)
    {
        const auto begin = std::chrono::steady_clock::now();
        const auto elapsed = [&]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        qpCount_ = qpFailures_ = 0;
        if (initial.model().type() != Scenario::Dynamics::Zoh)
            return {initial, "scp: the zoh dynamics model only", 0, SmoothingOutcome::Failed};
        const HeldInputDynamics &integrator = static_cast<const ZohDynamics &>(initial.model()).integrator();
        const unsigned int n = initial.numSpacecraft(), last = initial.numSteps();
        const CostType cost = getCostType();
        Trajectory x = initial;
        if (last < 2)
            return {x, "scp: nothing to optimize", 0};

        std::vector<Eigen::Vector3d> goalPosition(n);
        std::vector<Eigen::Quaterniond> goalAttitude(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            goalPosition[i] = x.at(last, i).position;
            goalAttitude[i] = x.at(last, i).attitude;
        }

        // Collisions get half-spaces; the rest is linearized at the points.
        std::vector<Pair> pairs;
        std::vector<const FormationConstraint *> others;
        for (const auto &c : constraints())
        {
            const std::vector<unsigned int> sc = c->spacecraft();
            if (dynamic_cast<const CollisionConstraint *>(c.get()) != nullptr && sc.size() == 2)
                pairs.push_back({sc[0], sc[1], c->screeningDistance()});
            else
                others.push_back(c.get());
        }

        // The pairs by (i, j), for the grid's close pairs.
        const auto pairKey = [n](unsigned int i, unsigned int j)
        { return static_cast<std::uint64_t>(std::min(i, j)) * n + std::max(i, j); };
        std::unordered_map<std::uint64_t, std::size_t> pairIndex;
        double largestRadius = 0.0;
        for (std::size_t c = 0; c < pairs.size(); ++c)
        {
            pairIndex[pairKey(pairs[c].i, pairs[c].j)] = c;
            largestRadius = std::max(largestRadius, pairs[c].radius);
        }
        SpatialGrid grid;
        std::vector<Eigen::AlignedBox3d> boxes(n);
        std::vector<std::pair<unsigned int, unsigned int>> close;

        std::vector<double> epsR(n, trustRegion_), epsQ(n, attitudeTrustRegion_), costs(n);
        for (unsigned int i = 0; i < n; ++i)
            costs[i] = SmoothingCost::evaluate(x, i, cost);
        std::vector<InteriorPointQp> solvers(n);
        for (InteriorPointQp &solver : solvers)
        {
            // The programs are proposals, certified after propagation: 1e-6 and one refinement step are
            // ample.
            InteriorPointQp::Settings settings = solver.getSettings();
            settings.tolerance = 1e-6;
            settings.refinementSteps = 1;
            solver.setSettings(settings);
        }
        const unsigned int threads = getThreads() == 0 ? defaultThreadCount() : getThreads();
        // With an exchange every process builds every program (the screening needs all of them) but
        // solves only its own; the results are shared once per iteration, and every decision after it
        // is taken on the same data in every process.
        const SpacecraftExchange *exchange = getExchange().get();
        const auto mine = [exchange](unsigned int i) { return exchange == nullptr || exchange->owns(i); };
        // The constraints' certified bounds (each certified on its own, so they can be split): on the
        // threads in contiguous slices, and with an exchange each process certifies its share (the
        // constraints c with c mod size == rank) and all receive every bound.
        const auto certifyHere =
            [&](const Trajectory &t, const std::vector<const FormationConstraint *> &list)
        {
            const std::size_t slices = std::min<std::size_t>(threads, (list.size() + 63) / 64);
            if (slices <= 1)
                return getVerifier().certifiedMargins(t, list);
            std::vector<std::vector<double>> parts(slices);
            parallelFor(static_cast<unsigned int>(slices), threads,
                        [&](unsigned int slice)
                        {
                            const auto from = list.begin() +
                                              static_cast<std::ptrdiff_t>(slice * list.size() / slices),
                                       to = list.begin() +
                                            static_cast<std::ptrdiff_t>((slice + 1) * list.size() / slices);
                            parts[slice] = getVerifier().certifiedMargins(t, {from, to});
                        });
            std::vector<double> bounds;
            for (const std::vector<double> &part : parts)
                bounds.insert(bounds.end(), part.begin(), part.end());
            return bounds;
        };
        const auto certify = [&](const Trajectory &t, const std::vector<const FormationConstraint *> &list)
        {
            if (exchange == nullptr)
                return certifyHere(t, list);
            std::vector<const FormationConstraint *> share;
            for (std::size_t c = 0; c < list.size(); ++c)
                if (exchange->owns(static_cast<unsigned int>(c)))
                    share.push_back(list[c]);
            const std::vector<double> mineBounds = certifyHere(t, share);
            std::vector<std::vector<double>> blocks(list.size());
            for (std::size_t c = 0, next = 0; c < list.size(); ++c)
                if (exchange->owns(static_cast<unsigned int>(c)))
                    blocks[c] = {mineBounds[next++]};
            exchange->allGather(blocks);
            std::vector<double> bounds(list.size());
            for (std::size_t c = 0; c < list.size(); ++c)
                bounds[c] = blocks[c].at(0);
            return bounds;
        };
        if (exchange != nullptr && !exchange->same(checksum(x)))
            throw std::runtime_error(
                "ScpSmoother: the processes start from different trajectories (each "
                "must plan the same path: the same seed, a planner that finished)");
        const double sqrt3 = std::sqrt(3.0);

        // A spacecraft whose trust regions both fell below their minimum stops moving.
        const auto canMove = [&](unsigned int i) {
            return epsR[i] >= minTrustRegion_ * trustRegion_ ||
                   epsQ[i] >= minTrustRegion_ * attitudeTrustRegion_;
        };
        const auto total = [&]
        {
            double sum = 0.0;
            for (const double c : costs)
                sum += c;
            return sum;
        };
        if (getProgressCallback())
            getProgressCallback()(0, total(), 0.0);

        std::string status = "scp: iteration limit";
        SmoothingOutcome outcome = SmoothingOutcome::IterationLimit;
        int iteration = 0;
        std::vector<std::unique_ptr<ScpSubproblem>> programs(n);
        std::vector<double> predicted(n, 0.0);
        std::vector<std::pair<double, double>> use(n, {0.0, 0.0});
        std::vector<char> moving(n, 0), solved(n, 0), recentlyRejected(n, 0);
        std::vector<double> translation(n), rotation(n);
        std::vector<GradientEntry> gradient;
        while (iteration < maxIterations_)
        {
            const bool late = elapsed() > timeLimit_;  // each process's clock: decided together
            if (exchange != nullptr ? exchange->any(late) : late)
            {
                status = "scp: time limit";
                outcome = SmoothingOutcome::TimeLimit;
                break;
            }
            ++iteration;
            const double before = total();
            for (unsigned int i = 0; i < n; ++i)
            {
                moving[i] = canMove(i);
                translation[i] = sqrt3 * epsR[i];
                rotation[i] = sqrt3 * epsQ[i];
            }
            parallelFor(n, threads,
                        [&](unsigned int i)
                        {
                            programs[i] = moving[i]
                                              ? std::make_unique<ScpSubproblem>(
                                                    x, i, integrator, cost, goalPosition[i], goalAttitude[i],
                                                    lowerBound(), upperBound(), epsR[i], epsQ[i])
                                              : nullptr;
                        });

            // Collision half-spaces, split at the pair's middle, for the pairs whose control points'
            // boxes, grown by the trust regions, come within the safe radius (SpatialGrid).
            for (unsigned int k = 0; k < last && !pairs.empty(); ++k)
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    Eigen::AlignedBox3d box;
                    for (const Eigen::Vector3d &point : controlPoints(x, k, i))
                        box.extend(point);
                    if (programs[i])
                    {
                        // Each control point moves at most epsR per axis (the trust region's rows).
                        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(epsR[i]);
                        box = Eigen::AlignedBox3d(box.min() - grow, box.max() + grow);
                    }
                    boxes[i] = box;
                }
                grid.closePairs(boxes, std::max(largestRadius, 1e-9), close);
                for (const auto &[i, j] : close)
                {
                    const auto found = pairIndex.find(pairKey(i, j));
                    if (found == pairIndex.end())
                        continue;
                    const Pair &p = pairs[found->second];
                    if (!programs[p.i] && !programs[p.j])
                        continue;
                    const auto a = controlPoints(x, k, p.i), b = controlPoints(x, k, p.j);
                    const std::array<Eigen::Vector3d, 3> d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
                    const Eigen::Vector3d eta = separatingDirection(d);
                    for (unsigned int m = 0; m < 3; ++m)
                    {
                        const double now = eta.dot(d[m]);
                        const double half = 0.5 * (std::min(p.radius, now) - now);
                        if (programs[p.i])
                            programs[p.i]->addControlPointRow(k, m, eta, eta.dot(a[m]) + half);
                        if (programs[p.j])
                            programs[p.j]->addControlPointRow(k, m, -eta, -eta.dot(b[m]) + half);
                    }
                }
            }

            // Pointing and other constraints at the free points.
            for (unsigned int k = 1; k < last && !others.empty(); ++k)
            {
                const FormationSnapshot snap = x.snapshot(k);
                for (const FormationConstraint *c : others)
                {
                    const double margin = c->margin(snap, ConstraintLimit::Safe);
                    if (margin > c->stepBound(snap, translation, rotation))
                        continue;
                    const std::vector<unsigned int> sc = c->spacecraft();
                    gradient.clear();
                    c->gradient(snap, AttitudeCoordinates::RotationVector, gradient);
                    // A margin the current trajectory lacks (it meets the true limit but not the
                    // safe one) is asked for in full, elastically: the shortfall, at most what is
                    // missing now, is penalized in the cost (the fuel of the spacecraft per 0.01
                    // of margin), so the trajectory recovers its safety gap as fast as the trust
                    // region allows.
                    const double parts = static_cast<double>(sc.size());
                    const double share = -margin / parts, shortfall = std::max(0.0, -margin) / parts;
                    for (const unsigned int i : sc)
                    {
                        if (!programs[i])
                            continue;
                        Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
                        for (const GradientEntry &e : gradient)
                            if (e.index / 6 == i)
                                g(static_cast<int>(e.index % 6)) += e.value;
                        programs[i]->addPointRow(k, g, share, shortfall, 100.0 * std::max(costs[i], 1e-6));
                    }
                }
            }

            // Solve, propagate and steer each spacecraft's move into y.
            Trajectory y = x;
            const ZohDynamics &model = static_cast<const ZohDynamics &>(x.model());
            // A process whose solve threw must not leave the others waiting in the exchange: all
            // learn of it there and end together.
            std::exception_ptr failure;
            try
            {
                parallelFor(n, threads,
                            [&](unsigned int i)
                            {
                                solved[i] = 0;
                                if (!programs[i] || !mine(i))
                                    return;
                                const InteriorPointQp::Solution s = solvers[i].solve(programs[i]->problem());
                                // The step is propagated exactly and certified afterwards, so a solve stopped
                                // at its iteration limit close to feasible is as good a proposal.
                                const bool usable = s.status == InteriorPointQp::Status::Solved ||
                                                    (s.status == InteriorPointQp::Status::IterationLimit &&
                                                     s.primalResidual <= 1e-6 && s.x.allFinite());
                                if (!usable)
                                {
                                    OMPL_DEBUG(
                                        "scp: spacecraft %u: program %s after %d iterations (primal "
                                        "residual %g, dual %g, gap %g)",
                                        i, statusName(s.status).c_str(), s.iterations, s.primalResidual,
                                        s.dualResidual, s.gap);
                                    return;
                                }
                                solved[i] = 1;
                                predicted[i] = programs[i]->currentCost() - s.objective;
                                use[i] = programs[i]->regionUse(s.x);
                                programs[i]->writeInputs(s.x, y);
                                propagate(y, i);
                                if (model.steerToRest(y, i, goalPosition[i], goalAttitude[i]) > 1e-9)
                                    solved[i] = 0;
                            });
            }
            catch (...)
            {
                if (exchange == nullptr)
                    throw;
                failure = std::current_exception();
            }
            if (exchange != nullptr)
            {
                if (exchange->any(failure != nullptr))
                {
                    if (failure)
                        std::rethrow_exception(failure);
                    throw std::runtime_error("ScpSmoother: another process's program failed");
                }
                // Per spacecraft: solved, predicted decrease, region use, then its moved samples.
                std::vector<std::vector<double>> blocks(n);
                for (unsigned int i = 0; i < n; ++i)
                    if (programs[i] && mine(i))
                    {
                        blocks[i] = {static_cast<double>(solved[i]), predicted[i], use[i].first,
                                     use[i].second};
                        if (solved[i])
                            appendSamples(y, i, blocks[i]);
                    }
                exchange->allGather(blocks);
                for (unsigned int i = 0; i < n; ++i)
                    if (programs[i] && !mine(i))
                    {
                        const std::vector<double> &b = blocks[i];
                        assert(b.size() >= 4 && "a spacecraft's owner sent no result");
                        solved[i] = b[0] != 0.0 ? 1 : 0;
                        predicted[i] = b[1];
                        use[i] = {b[2], b[3]};
                        if (solved[i])
                            readSamples(b.data() + 4, y, i);
                    }
            }

            // Keep the moves that lower the cost; then undo, until none is left, the moves of the
            // spacecraft of every constraint that is not proven over the whole motion.
            std::vector<char> changed(n, 0), rejected(n, 0);
            std::vector<double> newCost(n);
            bool progress = false;
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!programs[i])
                    continue;
                ++qpCount_;
                if (!solved[i])
                {
                    ++qpFailures_;
                    rejected[i] = 1;
                    copySpacecraft(x, i, y);
                    continue;
                }
                newCost[i] = SmoothingCost::evaluate(y, i, cost);
                const double scale = std::max(before / n, 1e-12);
                if (predicted[i] > tolerance_ * scale)
                    progress = true;
                if (newCost[i] < costs[i] - 1e-12 * scale && getVerifier().boundsExcursion(y, i) <= 1e-9)
                    changed[i] = 1;
                else
                {
                    OMPL_DEBUG("scp: spacecraft %u: move undone, cost %.8g -> %.8g (predicted decrease %.3g)",
                               i, costs[i], newCost[i], predicted[i]);
                    if (predicted[i] > tolerance_ * scale)
                        rejected[i] = 1;
                    copySpacecraft(x, i, y);
                }
            }
            // The first round checks every constraint of a moved spacecraft; a later one only those
            // that an undo of the round before changed (the others' configurations are the same).
            std::vector<char> touched = changed;
            for (;;)
            {
                std::vector<const FormationConstraint *> toCheck;
                for (const auto &c : constraints())
                {
                    bool moved = false, affected = false;
                    for (const unsigned int i : c->spacecraft())
                    {
                        moved = moved || changed[i];
                        affected = affected || touched[i];
                    }
                    if (moved && affected)
                        toCheck.push_back(c.get());
                }
                const std::vector<double> bounds = certify(y, toCheck);
                std::fill(touched.begin(), touched.end(), 0);
                bool undone = false;
                for (std::size_t c = 0; c < toCheck.size(); ++c)
                {
                    if (bounds[c] >= 0.0)
                        continue;
                    OMPL_DEBUG("scp: %s not proven (bound %g): its spacecraft's moves undone",
                               toCheck[c]->name().c_str(), bounds[c]);
                    for (const unsigned int i : toCheck[c]->spacecraft())
                        if (changed[i])
                        {
                            changed[i] = 0;
                            rejected[i] = 1;
                            touched[i] = 1;
                            copySpacecraft(x, i, y);
                            undone = true;
                        }
                }
                if (!undone)
                    break;
            }

            for (unsigned int i = 0; i < n; ++i)
            {
                if (changed[i])
                {
                    costs[i] = newCost[i];
                    // Grow only after two good steps in a row: a region that just failed is not
                    // doubled back into the failure. A position region much larger than the step
                    // only widens the screening, so it follows the steps down.
                    if (use[i].first > 0.9 && !recentlyRejected[i])
                        epsR[i] = std::min(2.0 * epsR[i], 64.0 * trustRegion_);
                    else if (use[i].first < 0.25)
                        epsR[i] = std::max(0.5 * epsR[i], 0.25 * trustRegion_);
                    if (use[i].second > 0.9 && !recentlyRejected[i])
                        epsQ[i] = std::min(2.0 * epsQ[i], 4.0 * attitudeTrustRegion_);
                }
                else if (rejected[i])
                {
                    epsR[i] *= 0.5;
                    epsQ[i] *= 0.5;
                }
                recentlyRejected[i] = rejected[i];
            }
            {
                int kept = 0, undone = 0;
                for (unsigned int i = 0; i < n; ++i)
                {
                    kept += changed[i];
                    undone += rejected[i];
                }
                OMPL_DEBUG("scp: iteration %d: cost %.10g, %d moves kept, %d undone", iteration, total(),
                           kept, undone);
            }
            x = std::move(y);
            if (getProgressCallback())
                getProgressCallback()(iteration, total(), 0.0);
            bool anyRejected = false;
            for (unsigned int i = 0; i < n; ++i)
                anyRejected = anyRejected || rejected[i];
            if (!anyRejected && (!progress || before - total() <= tolerance_ * before))
            {
                status = "scp: converged";
                outcome = SmoothingOutcome::Converged;
                break;
            }
            bool anyMoving = false;
            for (unsigned int i = 0; i < n; ++i)
                anyMoving = anyMoving || canMove(i);
            if (!anyMoving)
            {
                status = "scp: trust regions below their minimum";
                outcome = SmoothingOutcome::Converged;
                break;
            }
        }
        return {x, status + " after " + std::to_string(iteration) + " iterations", iteration, outcome};
    }
}  // namespace ompl_formation
