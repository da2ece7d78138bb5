#ifndef OMPL_FORMATION_SPACES_FORMATION_CONSTRAINT_
#define OMPL_FORMATION_SPACES_FORMATION_CONSTRAINT_

#include "ompl_formation/spaces/ConstraintModel.h"
#include "ompl_formation/spaces/FormationMotion.h"
#include "ompl_formation/spaces/FormationSnapshot.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief How a spacecraft's attitude is perturbed in a gradient.

        Coordinates of spacecraft i start at i * blockSize(): first d r_i (3 entries), then either
        - RotationVector (block of 6): a rotation vector d theta in the inertial frame, the attitude
          moving as q <- exp(d theta) * q (left perturbation); used by planners;
        - Quaternion (block of 7): the four components (x, y, z, w) of q, differentiating Eq. 2.12 as
          the polynomial it is (exact for non-unit q too); used by smoothers with q as variables. */
    enum class AttitudeCoordinates
    {
        RotationVector,
        Quaternion
    };

    /** \brief Coordinates per spacecraft for \a coordinates: 6 or 7. */
    constexpr std::size_t blockSize(AttitudeCoordinates coordinates)
    {
        return coordinates == AttitudeCoordinates::RotationVector ? 6 : 7;
    }

    /** \brief One scalar path constraint of a formation: collision avoidance (Eq. 2.10) or a pointing
        constraint (Eqs. 2.11, 2.13-2.15), evaluated on a FormationSnapshot.

        margin() > 0 where it holds (ConstraintModel's convention). Collision margins are lengths;
        pointing margins are differences of cosines, as in the seed's own form of the constraints. */
    class FormationConstraint
    {
      public:
        virtual ~FormationConstraint() = default;

        /** \brief Human-readable description, e.g. "collision sc1-sc2 (R 3.5)". */
        virtual std::string name() const = 0;

        /** \brief Signed margin at \a snapshot against \a limit. */
        virtual double margin(const FormationSnapshot &snapshot, ConstraintLimit limit) const = 0;

        /** \brief Appends d margin / d coordinates at \a snapshot to \a out, for the coordinates
            described by AttitudeCoordinates, spacecraft blocks placed at \a offset + i * blockSize. */
        virtual void gradient(const FormationSnapshot &snapshot, AttitudeCoordinates coordinates,
                              std::vector<GradientEntry> &out, std::size_t offset = 0) const = 0;

        /** \brief Upper bound of |d margin / dt| over the whole direct motion (t in [0, 1]). */
        virtual double rateBound(const FormationMotion &motion) const = 0;

        /** \brief Bound of |margin change| when each spacecraft i moves by at most \a translation[i]
            (length) and turns by at most \a rotation[i] (rad) from \a snapshot. */
        virtual double stepBound(const FormationSnapshot &snapshot, const std::vector<double> &translation,
                                 const std::vector<double> &rotation) const = 0;

        /** \brief True margin minus safe margin, >= 0. */
        virtual double safetyGap() const = 0;

        /** \brief For a constraint of two spacecraft i, j that a distance screen may leave out: a
            length D with margin >= ||r_i - r_j|| - D for both limits, and whose stepBound() and
            rateBound() are at most the change of r_i - r_j (translation[i] + translation[j], and the
            relative translation of the motion). FormationConstraintModel then evaluates it only for
            pairs a SpatialGrid finds close. +infinity (the default): always evaluated. */
        virtual double screeningDistance() const { return std::numeric_limits<double>::infinity(); }

        /** \brief The spacecraft the constraint depends on (one or two indices). */
        virtual std::vector<unsigned int> spacecraft() const = 0;
    };

    /** \brief Shared pointer to a FormationConstraint. */
    using FormationConstraintPtr = std::shared_ptr<const FormationConstraint>;
}  // namespace ompl_formation

#endif
