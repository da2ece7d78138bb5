#include "ompl_formation/ocp/OcpScenarioLoader.h"

#include "ompl_formation/ocp/DoubleIntegrator.h"
#include "ompl_formation/ocp/LinearFunction.h"
#include "ompl_formation/ocp/OcpSolver.h"
#include "ompl_formation/ocp/SquaredDistanceFunction.h"

#include "YamlReader.h"
#include "ompl_formation/common/InputFile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>

namespace ompl_formation
{
    namespace ocp
    {
        namespace
        {
            const double inf = std::numeric_limits<double>::infinity();
            // z = [x, y, vx, vy, ux, uy] for the planar double integrator.
            const std::vector<int> positionIndices{0, 1}, velocityIndices{2, 3}, inputIndices{4, 5};

            const double tiny = std::numeric_limits<double>::min();  // lower bound standing for "> 0"
            // Largest nodes per phase and check sub-samples per interval (docs/ocp.md).
            constexpr long long maxNodes = 10000, maxSubsamples = 1000;

            // An optional integer of at least \a lo (at most 1e8: counts that size the problem).
            int atLeast(const YamlReader &r, const std::string &key, int fallback, int lo)
            {
                return static_cast<int>(
                    r.integer(key, fallback, lo, 100000000LL, "an integer >= " + std::to_string(lo)));
            }

            Eigen::Vector2d point(const YamlReader &r, const std::string &key)
            {
                return r.vector(key, 2);
            }

            // A list of at least \a minimum points [x, y] at \a key (required); errors name the entry.
            std::vector<Eigen::Vector2d> points(const YamlReader &r, const std::string &key,
                                                std::size_t minimum)
            {
                if (!r.has(key))
                    r.fail(key, "missing required field");
                const YAML::Node n = r.node()[key];
                if (!n.IsSequence() || n.size() < minimum)
                    r.fail(key, "expected a list of at least " + std::to_string(minimum) + " points [x, y]");
                std::vector<Eigen::Vector2d> out;
                for (std::size_t i = 0; i < n.size(); ++i)
                {
                    const YAML::Node e = n[i];
                    double x = 0.0, y = 0.0;
                    if (!e.IsSequence() || e.size() != 2 || !YAML::convert<double>::decode(e[0], x) ||
                        !YAML::convert<double>::decode(e[1], y) || !std::isfinite(x) || !std::isfinite(y))
                        throw ScenarioError(r.file(), e.Mark().line + 1,
                                            r.field(key) + "[" + std::to_string(i) + "]",
                                            "expected a list of 2 numbers [x, y]");
                    out.emplace_back(x, y);
                }
                return out;
            }

            // Flags for one group of a link: a bool for all components or one per component.
            std::vector<bool> linkFlags(const YamlReader &r, const std::string &key)
            {
                if (!r.has(key))
                    return {true, true};
                const YAML::Node n = r.node()[key];
                bool a = false, b = false;
                if (n.IsSequence() && n.size() == 2 && YAML::convert<bool>::decode(n[0], a) &&
                    YAML::convert<bool>::decode(n[1], b))
                    return {a, b};
                if (n.IsScalar() && YAML::convert<bool>::decode(n, a))
                    return {a, a};
                r.fail(key, "expected true/false or a list of 2 of them");
            }

            NodeFunctionPtr squaredDistance(const std::vector<int> &indices, const Eigen::Vector2d &centre)
            {
                return std::make_shared<SquaredDistanceFunction>(indices, centre);
            }

            // Half-planes v_j^T (p - r_j) >= 0 with inward normals v_j (Eq. 4.59); fails if not convex.
            void addPolygon(const YamlReader &r, const std::string &key, Phase &phase,
                            std::vector<Eigen::Vector2d> &vertices)
            {
                vertices = points(r, key, 3);
                const std::size_t count = vertices.size();
                double area = 0.0;
                for (std::size_t i = 0; i < count; ++i)
                {
                    const Eigen::Vector2d &a = vertices[i], &b = vertices[(i + 1) % count];
                    area += a.x() * b.y() - b.x() * a.y();
                }
                if (std::abs(area) < 1e-12)
                    r.fail(key, "expected a polygon with non-zero area");
                const double orientation = area > 0.0 ? 1.0 : -1.0;  // counter-clockwise: inside on the left
                for (std::size_t i = 0; i < count; ++i)
                {
                    const Eigen::Vector2d &a = vertices[i], &b = vertices[(i + 1) % count],
                                          &c = vertices[(i + 2) % count];
                    const Eigen::Vector2d e = b - a, f = c - b;
                    if (orientation * (e.x() * f.y() - e.y() * f.x()) < -1e-12)
                        r.fail(key, "expected a convex polygon (vertex " + std::to_string((i + 1) % count) +
                                        " is reflex)");
                    const Eigen::Vector2d inward = orientation * Eigen::Vector2d(-e.y(), e.x()) / e.norm();
                    Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(6);
                    coefficients[0] =
                        inward.x();  // element-wise: GCC 12 warns spuriously on head(2) = Vector2d
                    coefficients[1] = inward.y();
                    phase.addPathConstraint(std::make_shared<LinearFunction>(coefficients, -inward.dot(a)),
                                            0.0, inf, "area side " + std::to_string(i + 1));
                }
            }

            OcpScenario read(const YAML::Node &root, const std::string &path)
            {
                const YamlReader r(root, path, "");
                r.allowOnly({"name", "description", "seed_reference", "seed_results", "vehicle", "start",
                             "goal", "obstacles", "phases", "links", "solver"});

                OcpScenario s;
                s.file = path;
                s.name = r.text("name");
                const std::string stem = std::filesystem::path(path).stem().string();
                if (s.name != stem)
                    r.fail("name", "expected the file's stem '" + stem + "', got '" + s.name + "'");
                s.description = r.text("description");
                s.seedReference = r.text("seed_reference");
                s.problem = MultiPhaseProblem(s.name);

                if (r.has("seed_results"))
                    for (const YamlReader &e : r.list("seed_results", false))
                    {
                        e.allowOnly({"software", "cost", "time_s", "calls"});
                        s.seedResults.push_back({e.text("software"), e.number("cost", 0.0, inf, ">= 0"),
                                                 e.number("time_s", 0.0, inf, ">= 0"),
                                                 atLeast(e, "calls", 0, 0)});
                    }

                // Vehicle: planar double integrator with speed and input bounds (Eqs. A.2-A.5).
                const YamlReader vehicle = r.child("vehicle");
                vehicle.allowOnly({"speed_min", "speed_max", "input_max"});
                const double speedMin = vehicle.number("speed_min", 0.0, 0.0, inf, ">= 0");
                const double speedMax =
                    vehicle.number("speed_max", inf, std::max(speedMin, tiny), inf, "> 0 and >= speed_min");
                const double inputMax = vehicle.number("input_max", inf, tiny, inf, "> 0");
                s.speedMax = speedMax;
                const auto dynamics = std::make_shared<DoubleIntegrator>(2);

                const auto endpoint = [&](const char *key, Eigen::VectorXd &lo, Eigen::VectorXd &hi)
                {
                    const YamlReader n = r.child(key);
                    n.allowOnly({"position", "velocity"});
                    lo = Eigen::VectorXd::Constant(4, -inf);
                    hi = Eigen::VectorXd::Constant(4, inf);
                    lo.head(2) = hi.head(2) = point(n, "position");
                    if (n.has("velocity"))
                        lo.tail(2) = hi.tail(2) = point(n, "velocity");
                };
                Eigen::VectorXd startLo, startHi, goalLo, goalHi;
                endpoint("start", startLo, startHi);
                endpoint("goal", goalLo, goalHi);
                s.problem.setStart(startLo, startHi);
                s.problem.setEnd(goalLo, goalHi);

                std::vector<std::pair<Eigen::Vector2d, double>> obstacles;
                if (r.has("obstacles"))
                    for (const YamlReader &o : r.list("obstacles", false))
                    {
                        o.allowOnly({"center", "radius"});
                        obstacles.emplace_back(point(o, "center"), o.number("radius", tiny, inf, "> 0"));
                        s.circles.push_back(
                            {obstacles.back().first, obstacles.back().second, "obstacle", -1});
                    }

                const std::vector<YamlReader> phases = r.list("phases", true);
                std::set<std::string> constraintNames;  // of every phase, for solver.initial_margin
                for (std::size_t k = 0; k < phases.size(); ++k)
                {
                    const YamlReader &pn = phases[k];
                    pn.allowOnly(
                        {"name", "nodes", "weight", "duration", "inside_circle", "inside_polygon", "guess"});
                    // Bounded: the guess and the NLP grow with the nodes (a fuzzed 1e8 ran for minutes).
                    Phase phase(
                        pn.text("name", "phase " + std::to_string(k + 1)), dynamics,
                        static_cast<int>(pn.integer("nodes", 20, 2, maxNodes, "an integer in [2, 10000]")));
                    if (speedMin > 0.0 || speedMax < inf)  // squared norms: smooth (Eq. 4.41)
                        phase.addPathConstraint(std::make_shared<SquaredDistanceFunction>(velocityIndices),
                                                speedMin * speedMin, speedMax * speedMax, "speed");
                    if (inputMax < inf)  // Eq. 4.42
                        phase.addPathConstraint(std::make_shared<SquaredDistanceFunction>(inputIndices), -inf,
                                                inputMax * inputMax, "input");
                    for (std::size_t i = 0; i < obstacles.size(); ++i)  // Eq. A.10
                        phase.addPathConstraint(squaredDistance(positionIndices, obstacles[i].first),
                                                obstacles[i].second * obstacles[i].second, inf,
                                                "obstacle " + std::to_string(i + 1));
                    const double weight = pn.number("weight", 1.0, tiny, inf, "> 0");
                    phase.setRunningCost(LinearFunction::constant(6, weight));  // Eq. 4.57, W^k constant

                    if (pn.has("duration"))
                    {
                        const YamlReader d = pn.child("duration");
                        d.allowOnly({"min", "max"});
                        const double lo = d.number("min", 0.0, 0.0, inf, ">= 0");
                        phase.setDurationBounds(lo, d.number("max", inf, lo, inf, ">= min"));
                    }
                    if (pn.has("inside_circle"))  // sensing area, Eq. 4.52
                    {
                        const YamlReader c = pn.child("inside_circle");
                        c.allowOnly({"center", "radius"});
                        const Eigen::Vector2d centre = point(c, "center");
                        const double radius = c.number("radius", tiny, inf, "> 0");
                        phase.addPathConstraint(squaredDistance(positionIndices, centre), -inf,
                                                radius * radius, "sensing area");
                        s.circles.push_back({centre, radius, "sensor", static_cast<int>(k)});
                    }
                    if (pn.has("inside_polygon"))
                    {
                        OcpScenario::Polygon polygon{{}, static_cast<int>(k), weight};
                        addPolygon(pn, "inside_polygon", phase, polygon.vertices);
                        s.polygons.push_back(std::move(polygon));
                    }

                    const YamlReader g = pn.child("guess");
                    g.allowOnly({"path", "duration"});
                    const std::vector<Eigen::Vector2d> route = points(g, "path", 2);
                    Eigen::MatrixXd waypoints(static_cast<Eigen::Index>(route.size()), 2);
                    double length = 0.0;
                    for (std::size_t i = 0; i < route.size(); ++i)
                    {
                        waypoints.row(static_cast<Eigen::Index>(i)) = route[i].transpose();
                        if (i > 0)
                            length += (route[i] - route[i - 1]).norm();
                    }
                    // Default: flown at the mid speed of the bounds (1 L/s when unbounded).
                    const double cruise = speedMax < inf ? 0.5 * (speedMin + speedMax) : 1.0;
                    const double fallback = std::max(length / cruise, phase.durationLower());
                    const double duration =
                        g.number("duration", fallback > 0.0 ? fallback : 1.0, tiny, inf, "> 0");
                    phase.setGuess(PhaseGuess::fromPath(waypoints, duration));
                    for (const auto &constraint : phase.pathConstraints())
                        constraintNames.insert(constraint.name);
                    s.problem.addPhase(std::move(phase));
                }

                if (r.has("links"))
                {
                    const std::vector<YamlReader> links = r.list("links", false);
                    if (links.size() + 1 != phases.size())
                        r.fail("links", "expected a list of " + std::to_string(phases.size() - 1) +
                                            " entries, one per phase boundary");
                    for (std::size_t k = 0; k < links.size(); ++k)
                    {
                        links[k].allowOnly({"position", "velocity", "input"});
                        std::vector<bool> state = linkFlags(links[k], "position");
                        const std::vector<bool> velocity = linkFlags(links[k], "velocity");
                        state.insert(state.end(), velocity.begin(), velocity.end());
                        s.problem.setLink(k, PhaseLink{state, linkFlags(links[k], "input")});
                    }
                }

                if (r.has("solver"))
                {
                    const YamlReader so = r.child("solver");
                    so.allowOnly({"tolerance", "max_iterations", "check_subsamples", "check_tolerance",
                                  "max_refinements", "bisection_rounds", "back_off_factor",
                                  "back_off_tolerances", "mu_strategy", "ipopt", "initial_margin", "hessian",
                                  "multi_start"});
                    OcpSolver::Options &o = s.solver;
                    if (so.has("multi_start"))
                    {
                        const YamlReader m = so.child("multi_start");
                        m.allowOnly({"starts", "seed", "position_sigma", "duration_sigma"});
                        OcpSolver::MultiStart &ms = o.multiStart;
                        ms.starts = atLeast(m, "starts", ms.starts, 1);
                        ms.seed = static_cast<std::uint64_t>(
                            m.integer("seed", static_cast<long long>(ms.seed), 0,
                                      std::numeric_limits<long long>::max(), "an integer >= 0"));
                        ms.positionSigma = m.number("position_sigma", ms.positionSigma, 0.0, inf, ">= 0");
                        ms.durationSigma = m.number("duration_sigma", ms.durationSigma, 0.0, inf, ">= 0");
                    }
                    o.tolerance = so.number("tolerance", o.tolerance, tiny, 1.0, "in (0, 1]");
                    o.maxIterations = atLeast(so, "max_iterations", o.maxIterations, 1);
                    o.checkSubsamples = static_cast<int>(so.integer(
                        "check_subsamples", o.checkSubsamples, 1, maxSubsamples, "an integer in [1, 1000]"));
                    o.checkTolerance = so.number("check_tolerance", o.checkTolerance, 0.0, inf, ">= 0");
                    o.maxRefinements = atLeast(so, "max_refinements", o.maxRefinements, 0);
                    o.bisectionRounds = atLeast(so, "bisection_rounds", o.bisectionRounds, 0);
                    o.backOffFactor = so.number("back_off_factor", o.backOffFactor, 0.0, inf, ">= 0");
                    o.backOffTolerances =
                        so.number("back_off_tolerances", o.backOffTolerances, 0.0, inf, ">= 0");
                    o.muStrategy = so.text("mu_strategy", o.muStrategy);
                    if (so.has("initial_margin"))
                    {
                        const YamlReader m = so.child("initial_margin");
                        for (const auto &entry : m.node())
                        {
                            const std::string name = entry.first.Scalar();
                            if (constraintNames.count(name) == 0)
                            {
                                std::string known;
                                for (const std::string &c : constraintNames)
                                    known += (known.empty() ? "" : ", ") + c;
                                m.fail(name, "no path constraint of that name; this problem has: " + known);
                            }
                            o.initialMargins.emplace_back(name, m.number(name, 0.0, inf, ">= 0"));
                        }
                    }
                    if (so.has("ipopt"))
                    {
                        const YamlReader ipopt = so.child("ipopt");
                        for (const auto &entry : ipopt.node())
                        {
                            const std::string name = entry.first.Scalar(), value = ipopt.text(name);
                            if (!OcpSolver::acceptsIpoptOption(name, value))
                                ipopt.fail(name, "Ipopt has no option '" + name + "' taking the value '" +
                                                     value + "' (see Ipopt's options reference)");
                            o.ipoptOptions.emplace_back(name, value);
                        }
                    }
                    if (o.muStrategy != "monotone" && o.muStrategy != "adaptive")
                        so.fail("mu_strategy",
                                "expected 'monotone' or 'adaptive', got '" + o.muStrategy + "'");
                    const std::string hessian = so.text("hessian", "exact");
                    if (hessian != "exact" && hessian != "limited-memory")
                        so.fail("hessian", "expected 'exact' or 'limited-memory', got '" + hessian + "'");
                    o.limitedMemoryHessian = hessian == "limited-memory";
                }
                try
                {
                    s.problem.validate();
                }
                catch (const std::invalid_argument &e)
                {
                    throw ScenarioError(path, r.line(), "", e.what());
                }
                return s;
            }
        }  // namespace

        OcpScenario OcpScenarioLoader::load(const std::string &path)
        {
            return parse(InputFile::read(path), path);
        }

        OcpScenario OcpScenarioLoader::parse(const std::string &text, const std::string &origin)
        {
            const YAML::Node root = YamlReader::parse(text, origin);
            return YamlReader::guarded(origin, [&] { return read(root, origin); });
        }
    }  // namespace ocp
}  // namespace ompl_formation
