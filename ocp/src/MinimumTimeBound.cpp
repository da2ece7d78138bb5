#include "ompl_formation/ocp/MinimumTimeBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_formation
{
    namespace ocp
    {
        namespace
        {
            const double inf = std::numeric_limits<double>::infinity();
            const double pi = 3.14159265358979323846;

            // A point (one vertex), a disc (its centre and radius) or a convex polygon (its vertices, any
            // order): all are the vertices' convex hull grown by radius, so one support function serves.
            struct Region
            {
                std::vector<Eigen::Vector2d> vertices;
                double radius{0.0};

                double support(const Eigen::Vector2d &a) const
                {
                    double h = -inf;
                    for (const Eigen::Vector2d &v : vertices)
                        h = std::max(h, a.dot(v));
                    return h + radius;
                }
            };

            // Intersection of regions; empty = the whole plane.
            using Set = std::vector<Region>;

            // Support of an intersection, over-estimated by the least support of its members (exact for
            // one member): it can only shrink the gaps below, so distances stay lower bounds.
            double support(const Set &set, const Eigen::Vector2d &a)
            {
                double h = inf;
                for (const Region &r : set)
                    h = std::min(h, r.support(a));
                return h;
            }

            void addUnit(std::vector<Eigen::Vector2d> &directions, const Eigen::Vector2d &d)
            {
                const double n = d.norm();
                if (n > 1e-12)
                    directions.push_back(d / n);
            }

            // Lower bound on the distance between S and E (L): the largest gap along a direction.
            double distance(const Set &s, const Set &e)
            {
                if (s.empty() || e.empty())
                    return 0.0;
                std::vector<Eigen::Vector2d> directions;
                for (int degree = 0; degree < 360; ++degree)
                    directions.emplace_back(std::cos(degree * pi / 180.0), std::sin(degree * pi / 180.0));
                for (const Region &a : s)
                    for (const Region &b : e)
                        for (const Eigen::Vector2d &p : a.vertices)
                            for (const Eigen::Vector2d &q : b.vertices)
                                addUnit(directions, q - p);
                for (const Set *set : {&s, &e})
                    for (const Region &r : *set)
                        for (std::size_t i = 0; r.vertices.size() > 1 && i < r.vertices.size(); ++i)
                        {
                            const Eigen::Vector2d edge =
                                r.vertices[(i + 1) % r.vertices.size()] - r.vertices[i];
                            addUnit(directions, Eigen::Vector2d(-edge.y(), edge.x()));
                            addUnit(directions, Eigen::Vector2d(edge.y(), -edge.x()));
                        }
                double gap = 0.0;
                for (const Eigen::Vector2d &a : directions)
                    gap = std::max(gap, -support(e, -a) - support(s, a));
                return gap;
            }

            // The given point, when the problem fixes both position coordinates there.
            void addFixedPoint(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper, Set &set)
            {
                if (lower.size() >= 2 && upper.size() >= 2 && lower.head(2) == upper.head(2) &&
                    lower.head(2).allFinite())
                    set.push_back({{Eigen::Vector2d(lower[0], lower[1])}, 0.0});
            }
        }  // namespace

        MinimumTimeBound::MinimumTimeBound(const OcpScenario &scenario)
        {
            const MultiPhaseProblem &problem = scenario.problem;
            const auto &phases = problem.phases();
            const std::size_t count = phases.size();

            std::vector<double> weights;
            for (const Phase &phase : phases)
            {
                const NodeFunction &cost = phase.runningCost();
                const double w =
                    cost.dependencies().empty() ? cost.value(Eigen::VectorXd::Zero(phase.pointSize())) : -1.0;
                if (!(w >= 0.0))
                {
                    reason_ = "phase '" + phase.name() + "' has no constant running cost W >= 0";
                    return;
                }
                weights.push_back(w);
            }

            // Regions each phase stays in: sensing discs and convex areas (obstacles only lengthen paths).
            std::vector<Set> regions(count);
            for (const auto &c : scenario.circles)
                if (c.role == "sensor" && c.phase >= 0 && static_cast<std::size_t>(c.phase) < count)
                    regions[static_cast<std::size_t>(c.phase)].push_back({{c.centre}, c.radius});
            for (const auto &p : scenario.polygons)
                if (p.phase >= 0 && static_cast<std::size_t>(p.phase) < count)
                    regions[static_cast<std::size_t>(p.phase)].push_back({p.vertices, 0.0});

            for (std::size_t k = 0; k < count; ++k)
            {
                Set from = regions[k], to = regions[k];
                if (k == 0)
                    addFixedPoint(problem.startLower(), problem.startUpper(), from);
                else if (problem.linked(k - 1, 0) && problem.linked(k - 1, 1))
                    from.insert(from.end(), regions[k - 1].begin(), regions[k - 1].end());
                if (k + 1 == count)
                    addFixedPoint(problem.endLower(), problem.endUpper(), to);
                else if (problem.linked(k, 0) && problem.linked(k, 1))
                    to.insert(to.end(), regions[k + 1].begin(), regions[k + 1].end());
                const double d = distance(from, to);
                const double travel = std::isfinite(scenario.speedMax) ? d / scenario.speedMax : 0.0;
                distances_.push_back(d);
                durations_.push_back(std::max(phases[k].durationLower(), travel));
                cost_ += weights[k] * durations_.back();
            }
            applicable_ = true;
        }
    }  // namespace ocp
}  // namespace ompl_formation
