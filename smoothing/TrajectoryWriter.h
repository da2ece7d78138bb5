#ifndef OMPL_FORMATION_SMOOTHING_TRAJECTORY_WRITER_
#define OMPL_FORMATION_SMOOTHING_TRAJECTORY_WRITER_

#include "ompl_formation/smoothing/SmoothingResult.h"
#include "ompl_formation/smoothing/Trajectory.h"
#include "ompl_formation/spaces/FormationConstraint.h"
#include "ompl_formation/spaces/FormationSetup.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Writes a Trajectory as trajectory.csv and trajectory.json (formats: docs/smoothing.md),
        each atomically (AtomicFile: a unique "<file>.partial-XXXXXX" renamed into place), so a reader
        never sees a partial file under the final name (a failed write leaves no file, or the previous
        one). Collision pairs' margins go into trajectory.json only for the pairs that come within the
        near margin (setNearMargin()), so that the file grows with spacecraft x steps plus the close
        pairs, not with all N(N-1)/2 pairs.
        Numbers are written in their shortest exact form; non-finite ones as null (JSON) or nan (CSV). */
    class TrajectoryWriter
    {
      public:
        /** \brief Writer naming spacecraft i \a names[i]; no constraint margins. */
        explicit TrajectoryWriter(std::vector<std::string> names);

        /** \brief Writer with the scenario name, spacecraft names and constraints of \a setup; its pointing
            definitions (type, spacecraft, body vector, inertial vector or target, angle), workspace box,
            collision radius and safety fraction go into trajectory.json for the figures and the viewer.
            The near margin is the scenario's collision radius R: a pair is written when its centres come
            within 2R. */
        explicit TrajectoryWriter(const FormationSetup &setup);

        /** \brief Constraints whose true margins at every point go into trajectory.json; default none
            (or the setup's). */
        void setConstraints(std::vector<FormationConstraintPtr> constraints)
        {
            constraints_ = std::move(constraints);
        }

        /** \brief Collision pairs whose true margin ||r_i - r_j|| - R stays above \a margin (length units)
            at every point are left out of trajectory.json's "constraints" (counted in
            "collision_pairs"); default +infinity (all pairs) for the writer from names, R for the writer
            from a setup. Pointing constraints are always written. \throws std::invalid_argument on NaN */
        void setNearMargin(double margin);

        /** \brief Writes \a directory/trajectory.csv and \a directory/trajectory.json (the directory must
            exist); with \a result, trajectory.json gets a "smoothing" object (result fields; \a smoother
            names the smoother). \throws std::runtime_error if a file cannot be written,
            std::invalid_argument on a spacecraft count mismatch. */
        void write(const std::string &directory, const Trajectory &trajectory,
                   const SmoothingResult *result = nullptr, const std::string &smoother = "") const;

        /** \brief Writes only the CSV file to \a path (atomically). */
        void writeCsv(const std::string &path, const Trajectory &trajectory) const;

        /** \brief Writes only the JSON file to \a path (atomically). */
        void writeJson(const std::string &path, const Trajectory &trajectory, const SmoothingResult *result,
                       const std::string &smoother) const;

      private:
        void check(const Trajectory &trajectory) const;

        /** The scenario's workspace box (length units), collision radius R and safety fraction s. */
        struct Geometry
        {
            Eigen::Vector3d lower, upper;
            double collisionRadius, safetyMargin;
        };

        std::string scenario_;
        std::vector<std::string> names_;
        std::vector<Scenario::Pointing> pointing_;
        std::vector<FormationConstraintPtr> constraints_;
        std::optional<Geometry> geometry_;
        double nearMargin_{std::numeric_limits<double>::infinity()};
    };
}  // namespace ompl_formation

#endif
