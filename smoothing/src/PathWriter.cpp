#include "ompl_formation/smoothing/PathWriter.h"

#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/spaces/PlaneConstraintModel.h"
#include "ompl_formation/spaces/PlaneSetup.h"

namespace ompl_formation
{
    void PathWriter::write(const ConstrainedSetup &setup, const ompl::geometric::PathGeometric &path,
                           const std::string &dir)
    {
        if (const FormationSetup *formation = FormationSetup::of(setup))
            writeFormation(*formation, path, dir);
        else
            writePlane(setup, path, dir);
    }

    void PathWriter::writeGeometry(JsonWriter &json, const Scenario &scenario)
    {
        json.beginObject("workspace")
            .field("lower", scenario.lowerBound)
            .field("upper", scenario.upperBound)
            .endObject();
        json.field("collision_radius", scenario.collisionRadius)
            .field("safety_margin", scenario.safetyMargin);
    }

    void PathWriter::writeGeometry(JsonWriter &json, const PlaneScenario &scenario)
    {
        json.beginObject("workspace")
            .field("lower", scenario.lowerBound)
            .field("upper", scenario.upperBound)
            .endObject();
        json.field("safety_margin", scenario.safetyMargin).beginArray("ellipses");
        for (const auto &e : scenario.ellipses)
            json.beginObject().field("center", e.center).field("axes", e.axes).endObject();
        json.endArray();
    }

    void PathWriter::writePlane(const ConstrainedSetup &setup, const ompl::geometric::PathGeometric &path,
                                const std::string &dir)
    {
        {
            AtomicFile csv(dir + "/path.csv");
            csv.stream() << "waypoint,x,y\n";
            for (std::size_t w = 0; w < path.getStateCount(); ++w)
            {
                const Eigen::Vector2d p = PlaneConstraintModel::point(path.getState(w));
                csv.stream() << w << "," << p.x() << "," << p.y() << "\n";
            }
            csv.commit();
        }
        AtomicFile file(dir + "/path.json");
        JsonWriter json(file.stream());
        json.beginObject().field("scenario", setup.getProblemName()).beginArray("waypoints");
        for (std::size_t w = 0; w < path.getStateCount(); ++w)
            json.beginArray()
                .value(PlaneConstraintModel::point(path.getState(w)).x())
                .value(PlaneConstraintModel::point(path.getState(w)).y())
                .endArray();
        json.endArray();
        // The problem's geometry and every ellipse's margins per waypoint, for formation-view.
        if (const auto *plane = dynamic_cast<const PlaneSetup *>(&setup))
            writeGeometry(json, plane->getScenario());
        const ConstraintModel &model = *setup.getModel();
        const auto count = static_cast<Eigen::Index>(path.getStateCount());
        Eigen::MatrixXd real(model.numConstraints(), count), safe(model.numConstraints(), count);
        for (Eigen::Index w = 0; w < count; ++w)
        {
            model.margins(path.getState(static_cast<std::size_t>(w)), ConstraintLimit::True, real.col(w));
            model.margins(path.getState(static_cast<std::size_t>(w)), ConstraintLimit::Safe, safe.col(w));
        }
        json.beginArray("constraints");
        for (std::size_t k = 0; k < model.numConstraints(); ++k)
        {
            const auto row = static_cast<Eigen::Index>(k);
            json.beginObject()
                .field("name", model.constraintName(k))
                .field("true_margin", Eigen::VectorXd(real.row(row).transpose()))
                .field("safe_margin", Eigen::VectorXd(safe.row(row).transpose()))
                .endObject();
        }
        json.endArray().endObject();
        file.commit();
    }

    void PathWriter::writeFormation(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                                    const std::string &dir)
    {
        const FormationStateSpace &space = *setup.getFormationSpace();
        const auto &craft = setup.getScenario().spacecraft;
        {
            AtomicFile csv(dir + "/path.csv");
            auto &out = csv.stream();
            out << "waypoint,spacecraft,x,y,z,qx,qy,qz,qw\n";
            for (std::size_t w = 0; w < path.getStateCount(); ++w)
                for (unsigned int i = 0; i < space.getNumSpacecraft(); ++i)
                {
                    const Eigen::Vector3d r = space.getPosition(path.getState(w), i);
                    const Eigen::Quaterniond q = space.getAttitude(path.getState(w), i);
                    out << w << "," << craft[i].name << "," << r.x() << "," << r.y() << "," << r.z() << ","
                        << q.x() << "," << q.y() << "," << q.z() << "," << q.w() << "\n";
                }
            csv.commit();
        }
        AtomicFile file(dir + "/path.json");
        JsonWriter json(file.stream());
        json.beginObject();
        json.field("scenario", setup.getScenario().name);
        std::vector<std::string> names;
        for (const auto &c : craft)
            names.push_back(c.name);
        json.field("spacecraft", names);
        writeGeometry(json, setup.getScenario());
        json.beginArray("waypoints");
        for (std::size_t w = 0; w < path.getStateCount(); ++w)
        {
            json.beginArray();
            for (unsigned int i = 0; i < space.getNumSpacecraft(); ++i)
            {
                const Eigen::Quaterniond q = space.getAttitude(path.getState(w), i);
                json.beginObject()
                    .field("position", space.getPosition(path.getState(w), i))
                    .field("attitude", Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()))
                    .endObject();
            }
            json.endArray();
        }
        json.endArray();
        json.endObject();
        file.commit();
    }
}  // namespace ompl_formation
