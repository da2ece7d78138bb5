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

        /** The cost per unit of shortfall of an elastic row of a spacecraft whose cost is \a cost: its
            fuel per 0.01 of margin (the same in its own rows and in a cluster's joint rows). */
        double elasticPenalty(double cost)
        {
            return 100.0 * std::max(cost, 1e-6);
        }

        /** The collision rows of pair \a pair in step \a k: the pair's control points \a a (of its
            first spacecraft) and \a b, and the separating direction \a eta from b to a. */
        struct CollisionRow
        {
            unsigned int k;
            std::size_t pair;
            std::array<Eigen::Vector3d, 3> a, b;
            Eigen::Vector3d eta;
        };

        /** The row of constraint \a constraint (of the others) at point \a k: its safe margin and its
            gradient in each of its spacecraft's (r, phi), in the order of its spacecraft(). */
        struct PointRow
        {
            unsigned int k;
            std::size_t constraint;
            double margin;
            std::vector<Eigen::Matrix<double, 6, 1>> g;
        };

        /** Rows G x <= h over a cluster's joint variables (G as triplets), and the cost of the
            variables they add after the programs' (elastic shortfalls). */
        struct JointRows
        {
            std::vector<Eigen::Triplet<double>> g;
            std::vector<double> h, extraCost;
        };

        /** A pair to cluster: tighter pairs (lower \a priority) first. */
        struct Link
        {
            double priority;
            unsigned int i, j;
        };

        /** The units of one iteration: the spacecraft with a program, grouped into clusters of at most
            \a limit by \a links, tightest first: two units merge when their sizes sum to at most
            \a limit. Sorted members, units in order of their first member (deterministic). */
        std::vector<std::vector<unsigned int>> clusters(
            unsigned int n, std::vector<Link> links,
            const std::vector<std::unique_ptr<ScpSubproblem>> &programs, unsigned int limit)
        {
            std::vector<unsigned int> root(n), size(n, 1);
            for (unsigned int i = 0; i < n; ++i)
                root[i] = i;
            const auto find = [&](unsigned int i)
            {
                while (root[i] != i)
                    i = root[i] = root[root[i]];
                return i;
            };
            std::stable_sort(links.begin(), links.end(),
                             [](const Link &a, const Link &b) { return a.priority < b.priority; });
            for (const Link &link : links)
            {
                if (!programs[link.i] || !programs[link.j])
                    continue;
                const unsigned int a = find(link.i), b = find(link.j);
                if (a == b || size[a] + size[b] > limit)
                    continue;
                root[std::max(a, b)] = std::min(a, b);
                size[std::min(a, b)] += size[std::max(a, b)];
            }
            std::vector<std::vector<unsigned int>> units;
            std::vector<int> unitOfRoot(n, -1);
            for (unsigned int i = 0; i < n; ++i)
            {
                if (!programs[i])
                    continue;
                const unsigned int r = find(i);
                if (unitOfRoot[r] < 0)
                {
                    unitOfRoot[r] = static_cast<int>(units.size());
                    units.emplace_back();
                }
                units[static_cast<std::size_t>(unitOfRoot[r])].push_back(i);
            }
            return units;
        }

        /** The first column of each of \a parts in their joint variables. */
        std::vector<int> columnOffsets(const std::vector<InteriorPointQp::Problem> &parts)
        {
            std::vector<int> offsets;
            int next = 0;
            for (const InteriorPointQp::Problem &part : parts)
            {
                offsets.push_back(next);
                next += static_cast<int>(part.q.size());
            }
            return offsets;
        }

        /** The joint rows of a cluster, \a members, over their joint variables (\a offsets, \a columns
            in all):
            - per pair of \a rows, eta . (P_i - P_j) >= min(R, now) on the three relative control points
              of its step (any point satisfying them keeps the pair R apart over the whole step; where
              the current trajectory does not meet R, not worse);
            - per row of \a points, the constraint linearized in all its spacecraft at once,
              sum_s g_s . (r_s - r-bar_s, phi_s) >= -margin, elastic as the per-spacecraft rows are (a
              shortfall up to what is missing now, at 100 times the spacecraft's \a costs per unit). */
        JointRows jointRows(const std::vector<CollisionRow> &rows,
                            const std::vector<const PointRow *> &points, const std::vector<Pair> &pairs,
                            const std::vector<const FormationConstraint *> &others,
                            const std::vector<std::unique_ptr<ScpSubproblem>> &programs,
                            const std::vector<unsigned int> &members, const std::vector<int> &offsets,
                            int columns, const std::vector<double> &costs)
        {
            const auto offsetOf = [&](unsigned int i)
            {
                const auto at = std::lower_bound(members.begin(), members.end(), i);
                assert(at != members.end() && *at == i);
                return offsets[static_cast<std::size_t>(at - members.begin())];
            };
            JointRows joint;
            std::vector<std::pair<int, double>> terms;
            const auto add = [&](double h)
            {
                const int index = static_cast<int>(joint.h.size());
                for (const auto &[column, coefficient] : terms)
                    joint.g.emplace_back(index, column, coefficient);
                joint.h.push_back(h);
            };
            for (const CollisionRow &row : rows)
            {
                const Pair &p = pairs[row.pair];
                for (unsigned int m = 0; m < 3; ++m)
                {
                    const double target = std::min(p.radius, row.eta.dot(row.a[m] - row.b[m]));
                    terms.clear();
                    // -eta . P_i + eta . P_j <= -target, the fixed control points' values on the right.
                    const double fixed =
                        programs[p.i]->controlPointTerms(row.k, m, -row.eta, offsetOf(p.i), terms) +
                        programs[p.j]->controlPointTerms(row.k, m, row.eta, offsetOf(p.j), terms);
                    if (!terms.empty())
                        add(-target - fixed);
                }
            }
            for (const PointRow *row : points)
            {
                const std::vector<unsigned int> sc = others[row->constraint]->spacecraft();
                terms.clear();
                // -sum_s g_s . (r_s, phi_s) - sigma <= margin - sum_s g_s . r-bar_s.
                double h = row->margin, penalty = 0.0;
                for (std::size_t s = 0; s < sc.size(); ++s)
                {
                    h += programs[sc[s]]->pointTerms(row->k, -row->g[s], offsetOf(sc[s]), terms);
                    penalty += elasticPenalty(costs[sc[s]]);
                }
                if (row->margin < 0.0)
                {
                    const int sigma = columns + static_cast<int>(joint.extraCost.size());
                    joint.extraCost.push_back(penalty);
                    terms.emplace_back(sigma, -1.0);
                    add(h);
                    terms.assign({{sigma, -1.0}});
                    add(0.0);
                    terms.assign({{sigma, 1.0}});
                    add(-row->margin);
                }
                else
                    add(h);
            }
            return joint;
        }

        /** Appends the entries of \a from, shifted by (\a row, \a column), to \a to. */
        void appendShifted(const Eigen::SparseMatrix<double> &from, int row, int column,
                           std::vector<Eigen::Triplet<double>> &to)
        {
            for (int c = 0; c < from.outerSize(); ++c)
                for (Eigen::SparseMatrix<double>::InnerIterator it(from, c); it; ++it)
                    to.emplace_back(static_cast<int>(it.row()) + row, static_cast<int>(it.col()) + column,
                                    it.value());
        }

        /** The block-diagonal program of \a parts (their variables at \a offsets) with \a rows appended
            to its inequalities. */
        InteriorPointQp::Problem jointProblem(const std::vector<InteriorPointQp::Problem> &parts,
                                              const std::vector<int> &offsets, const JointRows &rows)
        {
            int n = 0, p = 0, m = 0;
            for (const InteriorPointQp::Problem &part : parts)
            {
                n += static_cast<int>(part.q.size());
                p += static_cast<int>(part.b.size());
                m += static_cast<int>(part.h.size());
            }
            const int extra = static_cast<int>(rows.h.size()), columns = n;
            n += static_cast<int>(rows.extraCost.size());
            InteriorPointQp::Problem joint;
            joint.q.resize(n);
            for (std::size_t c = 0; c < rows.extraCost.size(); ++c)
                joint.q(columns + static_cast<int>(c)) = rows.extraCost[c];
            joint.b.resize(p);
            joint.h.resize(m + extra);
            std::vector<Eigen::Triplet<double>> pt, at, gt = rows.g;
            for (Eigen::Triplet<double> &t : gt)
                t = Eigen::Triplet<double>(t.row() + m, t.col(), t.value());
            int equalities = 0, inequalities = 0;
            for (std::size_t s = 0; s < parts.size(); ++s)
            {
                const InteriorPointQp::Problem &part = parts[s];
                joint.q.segment(offsets[s], part.q.size()) = part.q;
                joint.b.segment(equalities, part.b.size()) = part.b;
                joint.h.segment(inequalities, part.h.size()) = part.h;
                appendShifted(part.P, offsets[s], offsets[s], pt);
                appendShifted(part.A, equalities, offsets[s], at);
                appendShifted(part.G, inequalities, offsets[s], gt);
                equalities += static_cast<int>(part.b.size());
                inequalities += static_cast<int>(part.h.size());
            }
            for (int r = 0; r < extra; ++r)
                joint.h(m + r) = rows.h[static_cast<std::size_t>(r)];
            joint.P.resize(n, n);
            joint.P.setFromTriplets(pt.begin(), pt.end());
            joint.A.resize(p, n);
            joint.A.setFromTriplets(at.begin(), at.end());
            joint.G.resize(m + extra, n);
            joint.G.setFromTriplets(gt.begin(), gt.end());
            return joint;
        }

        /** 1/2 x'Px + q'x of \a problem. */
        double objective(const InteriorPointQp::Problem &problem, const Eigen::VectorXd &x)
        {
            double value = problem.q.dot(x);
            if (problem.P.nonZeros() > 0)
                value += 0.5 * x.dot(problem.P * x);
            return value;
        }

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

    void ScpSmoother::setClusterSize(unsigned int size)
    {
        clusterSize_ = static_cast<unsigned int>(positive(size, "the cluster size"));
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
        // Each process reads its own clock; the processes decide together.
        const auto overTime = [&]
        {
            const bool late = elapsed() > timeLimit_;
            return exchange != nullptr ? exchange->any(late) : late;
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
        std::vector<CollisionRow> rows;
        std::vector<double> gap(pairs.size());
        std::vector<unsigned int> unitOf(n, 0);
        std::vector<std::vector<CollisionRow>> jointCollisions;
        std::vector<PointRow> pointRows;
        std::vector<std::vector<const PointRow *>> jointPointRows;
        std::vector<Link> links;
        while (iteration < maxIterations_)
        {
            if (overTime())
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

            // Collision rows for the pairs whose control points' boxes, grown by the trust regions, come
            // within the safe radius (SpatialGrid); each pair's gap is its least margin over the rows.
            rows.clear();
            std::fill(gap.begin(), gap.end(), std::numeric_limits<double>::infinity());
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
                    CollisionRow row{
                        k, found->second, controlPoints(x, k, p.i), controlPoints(x, k, p.j), {}};
                    std::array<Eigen::Vector3d, 3> d;
                    for (unsigned int m = 0; m < 3; ++m)
                        d[m] = row.a[m] - row.b[m];
                    row.eta = separatingDirection(d);
                    for (unsigned int m = 0; m < 3; ++m)
                        gap[row.pair] = std::min(gap[row.pair], row.eta.dot(d[m]) - p.radius);
                    rows.push_back(row);
                }
            }

            // Pointing and other constraints at the free points whose margin can be used up inside the
            // trust regions.
            pointRows.clear();
            for (unsigned int k = 1; k < last && !others.empty(); ++k)
            {
                const FormationSnapshot snap = x.snapshot(k);
                for (std::size_t o = 0; o < others.size(); ++o)
                {
                    const FormationConstraint *c = others[o];
                    const double margin = c->margin(snap, ConstraintLimit::Safe);
                    if (margin > c->stepBound(snap, translation, rotation))
                        continue;
                    PointRow row{k, o, margin, {}};
                    c->gradient(snap, AttitudeCoordinates::RotationVector, gradient);
                    for (const unsigned int i : c->spacecraft())
                    {
                        Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
                        for (const GradientEntry &e : gradient)
                            if (e.index / 6 == i)
                                g(static_cast<int>(e.index % 6)) += e.value;
                        row.g.push_back(g);
                    }
                    gradient.clear();
                    pointRows.push_back(std::move(row));
                }
            }

            // Clusters: the moving spacecraft of the tightest pairs, merged pair by pair while a cluster
            // stays within the size limit, solve one joint program.
            // Links: the collision pairs that could close their gap inside the trust regions (along eta
            // each control point moves at most sqrt(3) epsR), least gap relative to the safe radius
            // first, and the two spacecraft of a pointing row: before the collision pairs on odd
            // iterations, after them on even ones, so that a size limit that parts a pair in one
            // iteration joins it in the next.
            links.clear();
            if (clusterSize_ > 1)
            {
                for (const PointRow &row : pointRows)
                {
                    const std::vector<unsigned int> sc = others[row.constraint]->spacecraft();
                    if (sc.size() == 2)
                        links.push_back(
                            {iteration % 2 == 1 ? -2.0 : std::numeric_limits<double>::max(), sc[0], sc[1]});
                }
                for (std::size_t c = 0; c < pairs.size(); ++c)
                {
                    const Pair &p = pairs[c];
                    if (gap[c] <= sqrt3 * (epsR[p.i] + epsR[p.j]))
                        links.push_back({gap[c] / p.radius, p.i, p.j});
                }
            }
            const std::vector<std::vector<unsigned int>> units = clusters(n, links, programs, clusterSize_);
            const auto sameUnit = [&](const std::vector<unsigned int> &sc)
            {
                for (const unsigned int i : sc)
                    if (!programs[i] || unitOf[i] != unitOf[sc[0]])
                        return false;
                return units[unitOf[sc[0]]].size() > 1;
            };
            for (unsigned int u = 0; u < units.size(); ++u)
                for (const unsigned int i : units[u])
                    unitOf[i] = u;

            // A pair of one cluster gets the exact rows eta . (P_i - P_j) >= R, a joint row of its program;
            // any other pair's are split at the pair's middle: each spacecraft keeps its own side, so
            // any mix of moved and unmoved units stays collision-free.
            for (std::vector<CollisionRow> &list : jointCollisions)
                list.clear();
            jointCollisions.resize(units.size());
            for (const CollisionRow &row : rows)
            {
                const Pair &p = pairs[row.pair];
                if (programs[p.i] && programs[p.j] && unitOf[p.i] == unitOf[p.j])
                {
                    jointCollisions[unitOf[p.i]].push_back(row);
                    continue;
                }
                for (unsigned int m = 0; m < 3; ++m)
                {
                    const double now = row.eta.dot(row.a[m] - row.b[m]);
                    const double half = 0.5 * (std::min(p.radius, now) - now);
                    if (programs[p.i])
                        programs[p.i]->addControlPointRow(row.k, m, row.eta, row.eta.dot(row.a[m]) + half);
                    if (programs[p.j])
                        programs[p.j]->addControlPointRow(row.k, m, -row.eta, -row.eta.dot(row.b[m]) + half);
                }
            }
            // A constraint of one cluster's spacecraft gets one joint row, the others a row per
            // spacecraft. A margin the current trajectory lacks (it meets the true limit but not the
            // safe one) is asked for in full, elastically: the shortfall, at most what is missing
            // now, is penalized in the cost (the fuel of the spacecraft per 0.01 of margin), so the
            // trajectory recovers its safety gap as fast as the trust region allows.
            for (std::vector<const PointRow *> &list : jointPointRows)
                list.clear();
            jointPointRows.resize(units.size());
            for (const PointRow &row : pointRows)
            {
                const std::vector<unsigned int> sc = others[row.constraint]->spacecraft();
                if (sc.size() > 1 && sameUnit(sc))
                {
                    jointPointRows[unitOf[sc[0]]].push_back(&row);
                    continue;
                }
                const double parts = static_cast<double>(sc.size());
                const double share = -row.margin / parts, shortfall = std::max(0.0, -row.margin) / parts;
                for (std::size_t s = 0; s < sc.size(); ++s)
                    if (programs[sc[s]])
                        programs[sc[s]]->addPointRow(row.k, row.g[s], share, shortfall,
                                                     elasticPenalty(costs[sc[s]]));
            }

            // Solve each unit's program, propagate and steer its spacecraft's moves into y.
            Trajectory y = x;
            const ZohDynamics &model = static_cast<const ZohDynamics &>(x.model());
            // A process whose solve threw must not leave the others waiting in the exchange: all
            // learn of it there and end together.
            std::exception_ptr failure;
            try
            {
                parallelFor(
                    static_cast<unsigned int>(units.size()), threads,
                    [&](unsigned int u)
                    {
                        const std::vector<unsigned int> &members = units[u];
                        for (const unsigned int i : members)
                            solved[i] = 0;
                        if (!mine(u))
                            return;
                        std::vector<InteriorPointQp::Problem> parts;
                        for (const unsigned int i : members)
                            parts.push_back(programs[i]->problem());
                        const std::vector<int> offsets = columnOffsets(parts);
                        const InteriorPointQp::Solution s =
                            members.size() == 1
                                ? solvers[members[0]].solve(parts[0])
                                : solvers[members[0]].solve(jointProblem(
                                      parts, offsets,
                                      jointRows(jointCollisions[u], jointPointRows[u], pairs, others,
                                                programs, members, offsets,
                                                offsets.back() + static_cast<int>(parts.back().q.size()),
                                                costs)));
                        // The step is propagated exactly and certified afterwards, so a solve stopped
                        // at its iteration limit close to feasible is as good a proposal.
                        const bool usable = s.status == InteriorPointQp::Status::Solved ||
                                            (s.status == InteriorPointQp::Status::IterationLimit &&
                                             s.primalResidual <= 1e-6 && s.x.allFinite());
                        if (!usable)
                        {
                            OMPL_DEBUG(
                                "scp: spacecraft %u (of %zu): program %s after %d iterations (primal "
                                "residual %g, dual %g, gap %g)",
                                members[0], members.size(), statusName(s.status).c_str(), s.iterations,
                                s.primalResidual, s.dualResidual, s.gap);
                            return;
                        }
                        for (std::size_t m = 0; m < members.size(); ++m)
                        {
                            const unsigned int i = members[m];
                            const Eigen::VectorXd part = s.x.segment(offsets[m], parts[m].q.size());
                            solved[i] = 1;
                            predicted[i] = programs[i]->currentCost() - objective(parts[m], part);
                            use[i] = programs[i]->regionUse(part);
                            programs[i]->writeInputs(part, y);
                            propagate(y, i);
                            if (model.steerToRest(y, i, goalPosition[i], goalAttitude[i]) > 1e-9)
                                solved[i] = 0;
                        }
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
                // Per unit (a process owns unit u as it would spacecraft u), per member: solved,
                // predicted decrease, region use, then its moved samples.
                std::vector<std::vector<double>> blocks(units.size());
                for (unsigned int u = 0; u < units.size(); ++u)
                    if (mine(u))
                        for (const unsigned int i : units[u])
                        {
                            blocks[u].insert(blocks[u].end(), {static_cast<double>(solved[i]), predicted[i],
                                                               use[i].first, use[i].second});
                            if (solved[i])
                                appendSamples(y, i, blocks[u]);
                        }
                exchange->allGather(blocks);
                const std::size_t samples = sampleDoubles * (last + 1);
                for (unsigned int u = 0; u < units.size(); ++u)
                {
                    if (mine(u))
                        continue;
                    const std::vector<double> &block = blocks[u];
                    std::size_t at = 0;
                    for (const unsigned int i : units[u])
                    {
                        assert(at + 4 <= block.size() && "a unit's owner sent no result");
                        solved[i] = block[at] != 0.0 ? 1 : 0;
                        predicted[i] = block[at + 1];
                        use[i] = {block[at + 2], block[at + 3]};
                        at += 4;
                        if (solved[i])
                        {
                            assert(at + samples <= block.size() && "a unit's owner sent too few samples");
                            readSamples(block.data() + at, y, i);
                            at += samples;
                        }
                    }
                }
            }

            // Past the limit after the solves, the moves are dropped rather than certified (at scale the
            // certification is as long as the solves): x, the last accepted trajectory, stands.
            if (overTime())
            {
                status = "scp: time limit";
                outcome = SmoothingOutcome::TimeLimit;
                --iteration;
                break;
            }

            // Keep the units' moves that lower their cost; then undo, until none is left, the moves of
            // the units of every constraint that is not proven over the whole motion (a cluster is
            // kept or undone whole: only its joint rows keep its own pairs apart).
            std::vector<char> changed(n, 0), rejected(n, 0);
            std::vector<double> newCost(n);
            bool progress = false;
            const double scale = std::max(before / n, 1e-12);
            for (const std::vector<unsigned int> &members : units)
            {
                ++qpCount_;
                bool usable = true, bounded = true;
                double was = 0.0, now = 0.0, expected = 0.0;
                for (const unsigned int i : members)
                {
                    usable = usable && solved[i];
                    if (!usable)
                        break;
                    newCost[i] = SmoothingCost::evaluate(y, i, cost);
                    bounded = bounded && getVerifier().boundsExcursion(y, i) <= 1e-9;
                    was += costs[i];
                    now += newCost[i];
                    expected += predicted[i];
                }
                const double size = static_cast<double>(members.size());
                if (usable && expected > tolerance_ * scale * size)
                    progress = true;
                if (usable && bounded && now < was - 1e-12 * scale * size)
                {
                    for (const unsigned int i : members)
                        changed[i] = 1;
                    continue;
                }
                if (!usable)
                    ++qpFailures_;
                else
                    OMPL_DEBUG(
                        "scp: spacecraft %u (of %zu): move undone, cost %.8g -> %.8g (predicted "
                        "decrease %.3g)",
                        members[0], members.size(), was, now, expected);
                for (const unsigned int i : members)
                {
                    if (!usable || expected > tolerance_ * scale * size)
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
                    for (const unsigned int j : toCheck[c]->spacecraft())
                        if (changed[j])
                            for (const unsigned int i : units[unitOf[j]])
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
