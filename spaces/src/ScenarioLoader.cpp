#include "ompl_formation/spaces/ScenarioLoader.h"

#include "YamlReader.h"
#include "ompl_formation/common/InputFile.h"
#include "ompl_formation/spaces/FormationSnapshot.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace ompl_formation
{
    namespace
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
        /** Smallest positive double: the lower bound of a field that must be above 0. */
        constexpr double positive = std::numeric_limits<double>::min();
        /** Largest workspace coordinate (docs/scenarios.md). */
        constexpr double maxCoordinate = 1e12;

        /** The fields every scenario file starts with. */
        template <class S>
        void readHeader(const YamlReader &root, const std::string &origin, S &sc)
        {
            sc.file = origin;
            sc.name = root.text("name");
            sc.description = root.text("description");
            sc.seedReference = root.text("seed_reference");
        }

        /** workspace: {lower, upper}, of dimension \a dim. */
        template <class V>
        void readWorkspace(const YamlReader &root, int dim, V &lower, V &upper)
        {
            const YamlReader ws = root.child("workspace");
            ws.allowOnly({"lower", "upper"});
            lower = ws.vector("lower", dim);
            upper = ws.vector("upper", dim);
            // Squared distances and the state space's extent must stay finite.
            for (const char *key : {"lower", "upper"})
                if ((std::string(key) == "lower" ? lower : upper).cwiseAbs().maxCoeff() > maxCoordinate)
                    ws.fail(key, "expected coordinates within +-1e12 length units");
            if (!(lower.array() < upper.array()).all())
                ws.fail("upper", "expected every upper bound above the lower bound");
        }

        Eigen::Matrix3d readInertia(const YamlReader &r)
        {
            const YAML::Node n = r.node()["inertia"];  // present: callers check has("inertia")
            if (n.IsSequence() && n.size() == 3)
            {
                const Eigen::Vector3d d = r.vector("inertia", 3);
                if (d.minCoeff() <= 0.0)
                    r.fail("inertia", "expected positive principal moments");
                return d.asDiagonal();
            }
            if (n.IsSequence() && n.size() == 9)
            {
                const Eigen::VectorXd v = r.vector("inertia", 9);
                Eigen::Matrix3d j;
                j << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
                if ((j - j.transpose()).norm() > 1e-9 * j.norm() ||
                    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(j).eigenvalues().minCoeff() <= 0.0)
                    r.fail("inertia", "expected a symmetric positive definite 3x3 matrix");
                return j;
            }
            r.fail("inertia", "expected [Jxx, Jyy, Jzz] or 9 numbers (3x3 row-major)");
        }

        Eigen::Quaterniond readAttitude(const YamlReader &pose)
        {
            if (!pose.has("attitude"))
                return Eigen::Quaterniond::Identity();
            const YamlReader a = pose.child("attitude");
            a.allowOnly({"quaternion", "axis", "angle_deg"});
            if (a.has("quaternion"))
            {
                if (a.has("axis") || a.has("angle_deg"))
                    a.fail("quaternion", "expected either quaternion or axis and angle_deg, not both");
                // Scaled first: the norm of [1e308, 1e308, 0, 0] overflows.
                Eigen::VectorXd q = a.vector("quaternion", 4);
                const double scale = q.cwiseAbs().maxCoeff();
                if (!(scale > 0.0) || !((q / scale).norm() * scale > 1e-12))
                    a.fail("quaternion", "expected a non-zero quaternion [x, y, z, w]");
                q = (q / scale).normalized();
                return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
            }
            const Eigen::Vector3d axis = a.direction("axis");
            const double angle = a.number("angle_deg", -360.0, 360.0, "an angle in [-360, 360] degrees");
            return Eigen::Quaterniond(Eigen::AngleAxisd(angle * M_PI / 180.0, axis));
        }

        void readPose(const YamlReader &s, const std::string &key, Eigen::Vector3d &position,
                      Eigen::Quaterniond &attitude, int &line)
        {
            const YamlReader pose = s.child(key);
            line = pose.line();
            pose.allowOnly({"position", "attitude"});
            position = pose.vector("position", 3);
            attitude = readAttitude(pose);
        }

        const std::map<std::string, Scenario::PointingType> &pointingTypes()
        {
            static const std::map<std::string, Scenario::PointingType> types{
                {"absolute_stay_outside", Scenario::PointingType::AbsoluteStayOutside},
                {"absolute_stay_inside", Scenario::PointingType::AbsoluteStayInside},
                {"relative_stay_outside", Scenario::PointingType::RelativeStayOutside},
                {"relative_stay_inside", Scenario::PointingType::RelativeStayInside}};
            return types;
        }

        unsigned int spacecraftIndex(const Scenario &sc, const YamlReader &c, const std::string &key)
        {
            const std::string name = c.text(key);
            const int i = sc.findSpacecraft(name);
            if (i < 0)
                c.fail(key, "unknown spacecraft '" + name + "'");
            return static_cast<unsigned int>(i);
        }

        Scenario::Pointing readPointing(const Scenario &sc,
                                        const std::map<std::string, Eigen::Vector3d> &inertial,
                                        const YamlReader &c)
        {
            Scenario::Pointing p;
            p.line = c.line();
            const std::string type = c.text("type");
            const auto it = pointingTypes().find(type);
            if (it == pointingTypes().end())
                c.fail(
                    "type",
                    "unknown constraint type '" + type +
                        "'; expected absolute_stay_outside, absolute_stay_inside, relative_stay_outside or "
                        "relative_stay_inside");
            p.type = it->second;
            const bool relative = p.type == Scenario::PointingType::RelativeStayOutside ||
                                  p.type == Scenario::PointingType::RelativeStayInside;
            if (relative)
                c.allowOnly({"type", "name", "spacecraft", "instrument", "target_spacecraft", "angle_deg"});
            else
                c.allowOnly({"type", "name", "spacecraft", "instrument", "target", "angle_deg"});
            if (c.has("name"))
                p.name = c.text("name");
            p.spacecraft = spacecraftIndex(sc, c, "spacecraft");
            p.instrument = c.text("instrument");
            const auto &instruments = sc.spacecraft[p.spacecraft].instruments;
            const auto inst = instruments.find(p.instrument);
            if (inst == instruments.end())
                c.fail("instrument", "unknown instrument '" + p.instrument + "' of spacecraft '" +
                                         sc.spacecraft[p.spacecraft].name + "'");
            p.bodyVector = inst->second;
            p.angleDeg = c.number("angle_deg", 0.0, 180.0, "an angle in [0, 180] degrees");
            if (relative)
            {
                p.target = spacecraftIndex(sc, c, "target_spacecraft");
                if (p.target == p.spacecraft)
                    c.fail("target_spacecraft", "expected a spacecraft other than the instrument's own");
            }
            else if (c.has("target") && c.node()["target"].IsScalar())
            {
                p.inertialName = c.text("target");
                const auto z = inertial.find(p.inertialName);
                if (z == inertial.end())
                    c.fail("target", "unknown inertial vector '" + p.inertialName +
                                         "'; expected a name from inertial_vectors or [x, y, z]");
                p.inertialVector = z->second;
            }
            else
                p.inertialVector = c.direction("target");
            return p;
        }

        Scenario::PlannerSettings readPlannerSettings(const YamlReader &root)
        {
            Scenario::PlannerSettings settings;
            if (!root.has("planner"))
                return settings;
            const YamlReader p = root.child("planner");
            p.allowOnly({"time_limit", "range", "ka", "seed", "step"});
            if (p.has("time_limit"))
                settings.timeLimit = p.number("time_limit", positive, Scenario::PlannerSettings::maxTimeLimit,
                                              "a positive time of at most 1e6 seconds");
            if (p.has("range"))
                settings.range = p.number("range", 0.0, inf, "a non-negative distance");
            if (p.has("ka"))
                settings.ka = p.number("ka", 0.0, inf, "a non-negative weight");
            if (p.has("seed"))
            {
                settings.seed = p.count("seed");
                if (*settings.seed < 1 || *settings.seed > Scenario::PlannerSettings::maxSeed)
                    p.fail("seed",
                           "expected an integer in [1, 4294967295], got " + std::to_string(*settings.seed));
            }
            if (p.has("step"))
                settings.step = p.number("step", 1e-12, inf, "a positive step length");
            return settings;
        }

        /** The step count of smoother \a s: T / dT when both are given, else at least a straight crossing
            of the workspace diagonal at the nominal speed (1 length unit per s, TimeParameterization). */
        void checkSteps(const Scenario &sc, const YamlReader &s)
        {
            const double dt = sc.smoother.timeStep.value_or(1.0);  // TimeParameterization's default
            const std::string key = sc.smoother.timeStep ? "time_step" : "total_time";
            const auto limit = static_cast<double>(Scenario::SmootherSettings::maxSteps);
            if (sc.smoother.totalTime)
            {
                const double steps = std::ceil(*sc.smoother.totalTime / dt - 1e-9);
                std::ostringstream m;
                m << "total_time / time_step gives " << steps << " steps; expected 2 to "
                  << Scenario::SmootherSettings::maxSteps;
                if (steps < 2.0 || steps > limit)
                    s.fail(key, m.str());
            }
            else if ((sc.upperBound - sc.lowerBound).norm() / dt > limit)
                s.fail(key, "expected a time step of at least the workspace diagonal / " +
                                std::to_string(Scenario::SmootherSettings::maxSteps) +
                                " s (a straight crossing at 1 length unit per s must fit in the step limit)");
        }

        void readSettings(Scenario &sc, const YamlReader &root)
        {
            sc.planner = readPlannerSettings(root);
            if (root.has("dynamics"))
            {
                const std::string model = root.text("dynamics");
                if (model == "zoh")
                    sc.dynamics = Scenario::Dynamics::Zoh;
                else if (model == "euler")
                    sc.dynamics = Scenario::Dynamics::Euler;
                else
                    root.fail("dynamics", "expected zoh or euler, got '" + model + "'");
            }
            if (root.has("smoother"))
            {
                const YamlReader s = root.child("smoother");
                s.allowOnly({"total_time", "time_step"});
                if (s.has("total_time"))
                    sc.smoother.totalTime = s.number("total_time", 1e-9, inf, "a positive time in seconds");
                if (s.has("time_step"))
                    sc.smoother.timeStep = s.number("time_step", 1e-9, inf, "a positive time in seconds");
                checkSteps(sc, s);
            }
        }

        Scenario read(const YAML::Node &doc, const std::string &origin)
        {
            const YamlReader root(doc, origin, "");
            root.allowOnly({"kind", "name", "description", "seed_reference", "workspace", "collision_radius",
                            "safety_margin", "inertia", "inertial_vectors", "spacecraft", "constraints",
                            "planner", "smoother", "dynamics"});
            if (root.has("kind") && root.text("kind") != "formation")
                root.fail("kind", "expected 'formation' here (plane files are loaded with loadPlane)");
            Scenario sc;
            readHeader(root, origin, sc);
            readWorkspace(root, 3, sc.lowerBound, sc.upperBound);
            if (root.has("collision_radius"))
                sc.collisionRadius = root.number("collision_radius", 0.0, inf, "a non-negative radius");
            if (root.has("safety_margin"))
                sc.safetyMargin = root.number("safety_margin", 0.0, 0.5, "a fraction in [0, 0.5]");
            const Eigen::Matrix3d inertia =
                root.has("inertia") ? readInertia(root) : Eigen::Matrix3d::Identity();

            std::map<std::string, Eigen::Vector3d> inertial;
            if (root.has("inertial_vectors"))
            {
                const YamlReader iv = root.child("inertial_vectors");
                for (const auto &entry : iv.node())
                {
                    const std::string key = entry.first.as<std::string>();
                    inertial[key] = iv.direction(key);
                }
            }

            for (const YamlReader &s : root.list("spacecraft", true))
            {
                s.allowOnly({"name", "start", "goal", "instruments", "inertia"});
                Scenario::Spacecraft craft;
                craft.name = s.name("name");
                if (sc.findSpacecraft(craft.name) >= 0)
                    s.fail("name", "duplicate spacecraft name '" + craft.name + "'");
                readPose(s, "start", craft.startPosition, craft.startAttitude, craft.startLine);
                readPose(s, "goal", craft.goalPosition, craft.goalAttitude, craft.goalLine);
                craft.inertia = s.has("inertia") ? readInertia(s) : inertia;
                if (s.has("instruments"))
                {
                    const YamlReader inst = s.child("instruments");
                    for (const auto &entry : inst.node())
                    {
                        const std::string key = entry.first.as<std::string>();
                        craft.instruments[key] = inst.direction(key);
                    }
                }
                sc.spacecraft.push_back(craft);
            }
            if (root.has("constraints"))
                for (const YamlReader &c : root.list("constraints", false))
                    sc.pointing.push_back(readPointing(sc, inertial, c));
            readSettings(sc, root);
            return sc;
        }

        /** Checks the start or goal of \a sc against its \a constraints (built once for both: with N
            spacecraft they are N(N-1)/2 collision pairs). */
        void checkPose(const Scenario &sc, const std::vector<FormationConstraintPtr> &constraints,
                       const char *which, bool start)
        {
            for (std::size_t i = 0; i < sc.spacecraft.size(); ++i)
            {
                const Eigen::Vector3d &r =
                    start ? sc.spacecraft[i].startPosition : sc.spacecraft[i].goalPosition;
                if ((r.array() < sc.lowerBound.array()).any() || (r.array() > sc.upperBound.array()).any())
                    throw ScenarioError(sc.file,
                                        start ? sc.spacecraft[i].startLine : sc.spacecraft[i].goalLine,
                                        "spacecraft[" + std::to_string(i) + "]." + which + ".position",
                                        std::string("the ") + which + " position of '" +
                                            sc.spacecraft[i].name + "' is outside the workspace bounds");
            }
            FormationSnapshot snap;
            snap.resize(sc.spacecraft.size());
            for (std::size_t i = 0; i < sc.spacecraft.size(); ++i)
                snap.set(i, start ? sc.spacecraft[i].startPosition : sc.spacecraft[i].goalPosition,
                         start ? sc.spacecraft[i].startAttitude : sc.spacecraft[i].goalAttitude);
            const std::size_t numCollision = constraints.size() - sc.pointing.size();
            for (std::size_t k = 0; k < constraints.size(); ++k)
            {
                const double m = constraints[k]->margin(snap, ConstraintLimit::Safe);
                if (m >= 0.0)
                    continue;
                std::ostringstream msg;
                msg << "the " << which << " violates '" << constraints[k]->name() << "' by " << -m
                    << " with the safety margin (" << (k < numCollision ? "length" : "cosine") << " units)";
                if (k < numCollision)
                {
                    const auto &first = sc.spacecraft[constraints[k]->spacecraft().front()];
                    throw ScenarioError(sc.file, start ? first.startLine : first.goalLine,
                                        std::string(which) + ".position", msg.str());
                }
                throw ScenarioError(sc.file, sc.pointing[k - numCollision].line,
                                    "constraints[" + std::to_string(k - numCollision) + "]", msg.str());
            }
        }
    }  // namespace

    namespace
    {
        /** Runs \a read on the one document of \a text, every YAML problem a ScenarioError. */
        template <class Read>
        auto guarded(const std::string &text, const std::string &origin, Read read)
        {
            const YAML::Node doc = YamlReader::parse(text, origin);
            return YamlReader::guarded(origin, [&] { return read(doc); });
        }

        Eigen::Vector2d inside(const YamlReader &r, const std::string &key, const Eigen::Vector2d &lo,
                               const Eigen::Vector2d &hi)
        {
            const Eigen::Vector2d p = r.vector(key, 2);
            if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any())
                r.fail(key, "expected a point inside the workspace");
            return p;
        }

        void checkPlaneEndpoint(const PlaneScenario &sc, const std::vector<YamlReader> &ellipses,
                                const char *which, const Eigen::Vector2d &p)
        {
            const PlaneConstraintModel model(sc.ellipses, sc.safetyMargin);
            for (std::size_t k = 0; k < sc.ellipses.size(); ++k)
            {
                const double m = model.margin(k, p, ConstraintLimit::Safe);
                if (m >= 0.0)
                    continue;
                std::ostringstream msg;
                msg << "the " << which << " violates '" << model.constraintName(k) << "' by " << -m
                    << " with the safety margin";
                throw ScenarioError(sc.file, ellipses[k].line(), "ellipses[" + std::to_string(k) + "]",
                                    msg.str());
            }
        }

        PlaneScenario readPlane(const YAML::Node &doc, const std::string &origin)
        {
            const YamlReader root(doc, origin, "");
            root.allowOnly({"kind", "name", "description", "seed_reference", "workspace", "start", "goal",
                            "safety_margin", "ellipses", "planner"});
            if (root.text("kind") != "plane")
                root.fail("kind", "expected 'plane'");
            PlaneScenario sc;
            readHeader(root, origin, sc);
            readWorkspace(root, 2, sc.lowerBound, sc.upperBound);
            sc.start = inside(root, "start", sc.lowerBound, sc.upperBound);
            sc.goal = inside(root, "goal", sc.lowerBound, sc.upperBound);
            if (root.has("safety_margin"))
                sc.safetyMargin = root.number("safety_margin", 0.0, 0.5, "a fraction in [0, 0.5]");
            const std::vector<YamlReader> ellipses = root.list("ellipses", false);
            for (const YamlReader &e : ellipses)
            {
                e.allowOnly({"center", "axes"});
                PlaneConstraintModel::Ellipse ellipse{e.vector("center", 2), e.vector("axes", 2)};
                if (!(ellipse.axes.minCoeff() > 0.0))
                    e.fail("axes", "expected positive semi-axes [A, B]");
                sc.ellipses.push_back(ellipse);
            }
            sc.planner = readPlannerSettings(root);
            checkPlaneEndpoint(sc, ellipses, "start", sc.start);
            checkPlaneEndpoint(sc, ellipses, "goal", sc.goal);
            return sc;
        }
    }  // namespace

    Scenario ScenarioLoader::parse(const std::string &text, const std::string &origin)
    {
        Scenario sc = guarded(text, origin, [&](const YAML::Node &doc) { return read(doc, origin); });
        checkEndpoints(sc);
        return sc;
    }

    Scenario ScenarioLoader::load(const std::string &path)
    {
        return parse(InputFile::read(path), path);
    }

    PlaneScenario ScenarioLoader::parsePlane(const std::string &text, const std::string &origin)
    {
        return guarded(text, origin, [&](const YAML::Node &doc) { return readPlane(doc, origin); });
    }

    PlaneScenario ScenarioLoader::loadPlane(const std::string &path)
    {
        return parsePlane(InputFile::read(path), path);
    }

    std::string ScenarioLoader::kindOf(const std::string &path)
    {
        return guarded(InputFile::read(path), path,
                       [&](const YAML::Node &doc) -> std::string
                       {
                           if (!doc.IsMap())
                               return "formation";
                           const YAML::Node kind = doc["kind"];
                           if (kind.IsDefined() && kind.IsScalar())
                               return kind.as<std::string>();
                           return "formation";
                       });
    }

    void ScenarioLoader::checkEndpoints(const Scenario &scenario)
    {
        const auto constraints = scenario.buildConstraints();
        checkPose(scenario, constraints, "start", true);
        checkPose(scenario, constraints, "goal", false);
    }
}  // namespace ompl_formation
