#include "ompl_formation/smoothing/TrajectoryWriter.h"

#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/spaces/PointingConstraint.h"

#include <cmath>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        /** CSV text of a number: JSON's shortest exact form, "nan" if not finite. */
        std::string csv(double v)
        {
            return std::isfinite(v) ? JsonWriter::number(v) : "nan";
        }

        /** One per-step series of a spacecraft as an array of vectors. */
        template <typename Get>
        void series(JsonWriter &w, const std::string &key, const Trajectory &t, unsigned int i, Get get)
        {
            w.beginArray(key);
            for (unsigned int k = 0; k <= t.numSteps(); ++k)
                w.field("", Eigen::VectorXd(get(t.at(k, i))));
            w.endArray();
        }

        std::string pointingType(Scenario::PointingType type, bool absolute)
        {
            const bool outside = type == Scenario::PointingType::AbsoluteStayOutside ||
                                 type == Scenario::PointingType::RelativeStayOutside;
            return std::string(absolute ? "absolute" : "relative") +
                   (outside ? "_stay_outside" : "_stay_inside");
        }
    }  // namespace

    TrajectoryWriter::TrajectoryWriter(std::vector<std::string> names) : names_(std::move(names)) {}

    TrajectoryWriter::TrajectoryWriter(const FormationSetup &setup)
        : scenario_(setup.getScenario().name),
          pointing_(setup.getScenario().pointing),
          constraints_(setup.getConstraintModel()->getConstraints()),
          geometry_(Geometry{setup.getScenario().lowerBound, setup.getScenario().upperBound,
                             setup.getScenario().collisionRadius, setup.getScenario().safetyMargin}),
          nearMargin_(setup.getScenario().collisionRadius)
    {
        for (const auto &s : setup.getScenario().spacecraft)
            names_.push_back(s.name);
    }

    void TrajectoryWriter::setNearMargin(double margin)
    {
        if (std::isnan(margin))
            throw std::invalid_argument("TrajectoryWriter::setNearMargin: expected a number, got NaN");
        nearMargin_ = margin;
    }

    void TrajectoryWriter::check(const Trajectory &trajectory) const
    {
        if (trajectory.numSpacecraft() != names_.size())
            throw std::invalid_argument("TrajectoryWriter: " + std::to_string(names_.size()) + " names for " +
                                        std::to_string(trajectory.numSpacecraft()) + " spacecraft");
    }

    void TrajectoryWriter::write(const std::string &directory, const Trajectory &trajectory,
                                 const SmoothingResult *result, const std::string &smoother) const
    {
        writeCsv(directory + "/trajectory.csv", trajectory);
        writeJson(directory + "/trajectory.json", trajectory, result, smoother);
    }

    void TrajectoryWriter::writeCsv(const std::string &path, const Trajectory &trajectory) const
    {
        check(trajectory);
        AtomicFile file(path);
        std::ostream &out = file.stream();
        out << "step,time,spacecraft,x,y,z,vx,vy,vz,qx,qy,qz,qw,wx,wy,wz,Tx,Ty,Tz,Mx,My,Mz\n";
        for (unsigned int k = 0; k <= trajectory.numSteps(); ++k)
            for (unsigned int i = 0; i < trajectory.numSpacecraft(); ++i)
            {
                const SpacecraftSample &s = trajectory.at(k, i);
                out << k << ',' << csv(k * trajectory.timeStep()) << ',' << names_[i];
                const Eigen::Vector4d q = s.attitude.coeffs();
                for (const Eigen::Vector3d *v : {&s.position, &s.velocity})
                    for (int c = 0; c < 3; ++c)
                        out << ',' << csv((*v)(c));
                for (int c = 0; c < 4; ++c)
                    out << ',' << csv(q(c));
                for (const Eigen::Vector3d *v : {&s.rate, &s.force, &s.torque})
                    for (int c = 0; c < 3; ++c)
                        out << ',' << csv((*v)(c));
                out << '\n';
            }
        file.commit();
    }

    void TrajectoryWriter::writeJson(const std::string &path, const Trajectory &trajectory,
                                     const SmoothingResult *result, const std::string &smoother) const
    {
        check(trajectory);
        AtomicFile file(path);
        JsonWriter w(file.stream());
        const unsigned int last = trajectory.numSteps();
        w.beginObject();
        w.field("format", "ompl_formation trajectory 1");
        w.field("scenario", scenario_);
        w.field("time_step", trajectory.timeStep());
        w.field("num_steps", static_cast<long long>(last));
        w.field("duration", trajectory.duration());
        Eigen::VectorXd time(last + 1);
        for (unsigned int k = 0; k <= last; ++k)
            time(k) = k * trajectory.timeStep();
        w.field("time", time);
        if (geometry_)
        {
            w.beginObject("workspace").field("lower", geometry_->lower).field("upper", geometry_->upper);
            w.endObject();
            w.field("collision_radius", geometry_->collisionRadius);
            w.field("safety_margin", geometry_->safetyMargin);
        }
        w.beginArray("spacecraft");
        for (unsigned int i = 0; i < trajectory.numSpacecraft(); ++i)
        {
            const Eigen::Matrix3d j = trajectory.inertia(i).transpose();  // row-major below
            w.beginObject();
            w.field("name", names_[i]);
            w.field("inertia", Eigen::Map<const Eigen::VectorXd>(j.data(), 9));
            series(w, "position", trajectory, i, [](const SpacecraftSample &s) { return s.position; });
            series(w, "velocity", trajectory, i, [](const SpacecraftSample &s) { return s.velocity; });
            series(w, "attitude", trajectory, i,
                   [](const SpacecraftSample &s) { return Eigen::Vector4d(s.attitude.coeffs()); });
            series(w, "rate", trajectory, i, [](const SpacecraftSample &s) { return s.rate; });
            series(w, "force", trajectory, i, [](const SpacecraftSample &s) { return s.force; });
            series(w, "torque", trajectory, i, [](const SpacecraftSample &s) { return s.torque; });
            w.endObject();
        }
        w.endArray();
        // The scenario's pointing constraints as defined (body vectors in the body frame).
        w.beginArray("pointing");
        for (const Scenario::Pointing &p : pointing_)
        {
            const bool absolute = p.type == Scenario::PointingType::AbsoluteStayOutside ||
                                  p.type == Scenario::PointingType::AbsoluteStayInside;
            w.beginObject();
            w.field("name", p.name);
            w.field("type", pointingType(p.type, absolute));
            w.field("spacecraft", static_cast<long long>(p.spacecraft));
            w.field("instrument", p.instrument);
            w.field("body_vector", Eigen::VectorXd(p.bodyVector.normalized()));
            if (absolute)
            {
                w.field("inertial_vector", Eigen::VectorXd(p.inertialVector.normalized()));
                w.field("inertial_name", p.inertialName);
            }
            else
                w.field("target", static_cast<long long>(p.target));
            w.field("angle_deg", p.angleDeg);
            w.endObject();
        }
        w.endArray();
        // Every pointing constraint's margins per point, and every collision pair's that comes within the
        // near margin, pointing ones also their cosine z^T y, the inertial body vector y and the cone axis
        // z per point (seed Figs. 2.2-2.3, 2.6-2.9). The snapshots are made once: per constraint they
        // would cost spacecraft x steps x constraints.
        std::vector<FormationSnapshot> snapshots;
        snapshots.reserve(last + 1);
        for (unsigned int k = 0; k <= last; ++k)
            snapshots.push_back(trajectory.snapshot(k));
        std::size_t pairs = 0, pairsWritten = 0;
        Eigen::VectorXd safe(last + 1), real(last + 1), cosine(last + 1);
        w.beginArray("constraints");
        for (const FormationConstraintPtr &c : constraints_)
        {
            const auto *pointing = dynamic_cast<const PointingConstraint *>(c.get());
            for (unsigned int k = 0; k <= last; ++k)
                real(k) = c->margin(snapshots[k], ConstraintLimit::True);
            if (!pointing)
            {
                ++pairs;
                // NaN margins (a broken trajectory) are written, never hidden.
                if (!(real.minCoeff() <= nearMargin_) && real.allFinite())
                    continue;
                ++pairsWritten;
            }
            std::vector<Eigen::Vector3d> vectors, axes;
            for (unsigned int k = 0; k <= last; ++k)
            {
                safe(k) = c->margin(snapshots[k], ConstraintLimit::Safe);
                if (pointing)
                {
                    vectors.push_back(pointing->inertialVector(snapshots[k]));
                    axes.push_back(pointing->direction(snapshots[k]));
                    cosine(k) = axes.back().dot(vectors.back());
                }
            }
            w.beginObject();
            w.field("name", c->name());
            w.field("kind", pointing ? "pointing" : "collision");
            std::vector<std::string> involved;
            for (const unsigned int i : c->spacecraft())
                involved.push_back(names_.at(i));
            w.field("spacecraft", involved);
            w.field("true_margin", real);
            w.field("safe_margin", safe);
            if (pointing)
            {
                w.field("sense", pointing->sign() > 0.0 ? "inside" : "outside");
                w.field("cos_limit", pointing->cosLimit(ConstraintLimit::True));
                w.field("cos_limit_safe", pointing->cosLimit(ConstraintLimit::Safe));
                w.field("cosine", cosine);
                w.beginArray("vector");
                for (const Eigen::Vector3d &v : vectors)
                    w.field("", Eigen::VectorXd(v));
                w.endArray();
                w.beginArray("axis");
                for (const Eigen::Vector3d &v : axes)
                    w.field("", Eigen::VectorXd(v));
                w.endArray();
            }
            w.endObject();
        }
        w.endArray();
        w.field("near_margin", nearMargin_);
        w.field("collision_pairs", static_cast<long long>(pairs));
        w.field("collision_pairs_written", static_cast<long long>(pairsWritten));
        if (result)
        {
            const TrajectoryVerification &v = result->verification;
            w.beginObject("smoothing");
            w.field("smoother", smoother);
            w.field("status", result->status);
            w.field("cost", costTypeName(result->cost));
            w.field("cost_before", result->costBefore);
            w.field("cost_after", result->costAfter);
            w.field("cost_lower_bound", result->costLowerBound);
            w.field("smoothing_time_s", result->smoothingTimeS);
            w.field("iterations", result->iterations);
            w.field("min_margin_fine", result->minMarginFine);
            w.field("min_margin_certified", result->verification.minMarginCertified);
            w.field("worst_constraint", v.worstConstraint);
            w.field("worst_time", v.worstTime);
            w.field("max_dynamics_residual", result->maxDynamicsResidual);
            w.field("max_boundary_error", v.maxBoundaryError);
            w.field("feasible", result->feasible);
            w.field("fallback", result->fallback);
            w.endObject();
        }
        w.endObject();
        file.commit();
    }
}  // namespace ompl_formation
