#ifndef OMPL_FORMATION_SMOOTHING_TRAJECTORY_VERIFIER_
#define OMPL_FORMATION_SMOOTHING_TRAJECTORY_VERIFIER_

#include "ompl_formation/smoothing/Trajectory.h"
#include "ompl_formation/spaces/FormationConstraint.h"
#include "ompl_formation/spaces/FormationSetup.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief What checking a trajectory found (TrajectoryVerifier::verify()). */
    struct TrajectoryVerification
    {
        /** \brief Smallest true margin (ConstraintLimit::True) over every point and sub-sample;
            +infinity without constraints. A sample, not a bound: the margin may be smaller between
            the sub-samples (see minMarginCertified). Units of the constraint (length or cosine). */
        double minMarginFine{0.0};
        /** \brief Name of the constraint attaining minMarginFine ("" without constraints). */
        std::string worstConstraint;
        /** \brief Time of minMarginFine, s. */
        double worstTime{0.0};
        /** \brief Proven lower bound of the true margin of every constraint over the whole continuous
            motion of the trajectory's DynamicsModel (every instant of every step, the points included);
            +infinity without constraints. Once a violating instant is found (of any constraint), the
            refinement goes on only until every bound is within CertificationLimits::tolerance of the worst
            one found, so the value is then the true minimum to that tolerance (unless
            certificationIncomplete). It is -infinity where a stepBound() is unbounded (a pointing
            constraint through coinciding spacecraft). Exact up to rounding (about 1e-15 relative).
            Units of the constraint (length or cosine). */
        double minMarginCertified{0.0};
        /** \brief Name of the constraint attaining minMarginCertified ("" without constraints). */
        std::string certifiedWorstConstraint;
        /** \brief Middle of the interval of time attaining minMarginCertified, s. */
        double certifiedWorstTime{0.0};
        /** \brief Smallest true margin actually evaluated by the certification (at the middles of its
            intervals): an upper bound of the true minimum, so a negative value proves a violation;
            +infinity without constraints. Units of the constraint. */
        double minMarginWitnessed{0.0};
        /** \brief Number of (step, constraint) pairs whose refinement stopped at the depth or evaluation
            limits (CertificationLimits) with an interval neither proven nor within the tolerance of a
            violation found; their bound is still a valid, if loose, part of minMarginCertified. */
        unsigned int certificationIncomplete{0};
        /** \brief Constraint evaluations (margin and stepBound pairs) the certification used. */
        std::size_t certificationEvaluations{0};
        /** \brief Largest residual of the trajectory's own dynamics model over k = 0..K-1: each point
            k + 1 against DynamicsModel::step() from point k: position (length), velocity (length / s)
            and body rate (rad/s) as norms of the difference; the attitude as the eigen-axis angle (rad)
            between the written and the propagated one for `zoh`. For `euler` the attitude keeps the
            seed's meaning: the part of q(k+1) - Eq. 2.21 orthogonal to q(k) (the part along q(k) is the
            norm growth of the first-order map, which the seed's repair, Smoother-Step line 4, removes
            by normalizing; it is reported as maxStepRotation instead). */
        double maxDynamicsResidual{0.0};
        /** \brief Which model, part and step attains maxDynamicsResidual, e.g.
            "zoh step (attitude) sc 2 step 7" (step k: from point k to point k + 1). */
        std::string worstResidual;
        /** \brief Largest eigen-axis turn of a spacecraft within one step, rad. Eq. 2.21 is first order:
            it grows |q| by 1 - cos(phi / 2) per step of turn phi, and the normalized map differs from
            the exact rotation by about phi^3 / 16. */
        double maxStepRotation{0.0};
        /** \brief Largest error of the boundary conditions: positions (length) and eigen-axis angles
            (rad) against start and goal, and r-dot, w at both ends against rest. */
        double maxBoundaryError{0.0};
        /** \brief Largest excursion of a position outside the workspace bounds (length, 0 inside) over
            the whole motion: the written points and, exactly, the extremes of every coordinate within
            every step (quadratic in time for `zoh`, linear for `euler`). */
        double maxBoundsViolation{0.0};

        /** \brief True when minMarginCertified >= 0 (every constraint proven over the whole motion), and
            the residual, boundary error and bounds excursion are at most \a tolerance. */
        bool ok(double tolerance) const
        {
            return minMarginCertified >= 0.0 && maxDynamicsResidual <= tolerance &&
                   maxBoundaryError <= tolerance && maxBoundsViolation <= tolerance;
        }
    };

    /** \brief Limits of the bisection that certifies the margins between the points
        (TrajectoryVerifier::setCertificationLimits()). */
    struct CertificationLimits
    {
        /** \brief Deepest bisection level: the shortest interval is dt / 2^maxDepth. */
        unsigned int maxDepth{24};
        /** \brief Constraint evaluations allowed per step and constraint (the whole step counts as one);
            a few more (at most maxDepth) may be spent closing the intervals already split. */
        unsigned int budget{20000};
        /** \brief Once a violating instant is found, how close (units of the constraint) every bound must
            come to the worst margin found before the refinement stops; > 0. */
        double tolerance{1e-4};
    };

    /** \brief Checks a smoothed trajectory against the problem as stated: the true path constraints
        (no safety margin) over the whole continuous motion, the trajectory's own dynamics model, the
        rest-to-rest boundary conditions and the workspace bounds. The seed guarantees feasibility only
        at the points and adds a margin (section 2.2.2); sub-samples between the points
        (Trajectory::snapshot(k, s)) measure what happens in between, and a bisection with the proven
        motion bounds of the model (DynamicsModel::motionBound(), FormationConstraint::stepBound())
        certifies it. */
    class TrajectoryVerifier
    {
      public:
        /** \brief Verifier for the problem of \a setup (constraints, start, goal, bounds). */
        explicit TrajectoryVerifier(const FormationSetup &setup);

        /** \brief Verifier for \a constraints, start and goal configurations, and bounds. */
        TrajectoryVerifier(std::vector<FormationConstraintPtr> constraints, FormationSnapshot start,
                           FormationSnapshot goal, Eigen::Vector3d lower, Eigen::Vector3d upper);

        /** \brief Sub-samples per step (>= 1; s = j / n, j = 0..n-1, plus the last point); default 10. */
        void setSubSamples(unsigned int n);
        /** \brief See setSubSamples(). */
        unsigned int getSubSamples() const { return subSamples_; }

        /** \brief Limits of the certification's bisection; \throws std::invalid_argument if
            tolerance is not positive and finite. */
        void setCertificationLimits(const CertificationLimits &limits);
        /** \brief See setCertificationLimits(). */
        const CertificationLimits &getCertificationLimits() const { return limits_; }

        /** \brief Checks \a trajectory. \throws std::invalid_argument on a spacecraft count mismatch. */
        TrajectoryVerification verify(const Trajectory &trajectory) const;

        /** \brief Per constraint of \a constraints, a proven lower bound of its true margin over the whole
            continuous motion of \a trajectory (every instant of every step), each certified on its own
            (as TrajectoryVerification::minMarginCertified, but a violation of one constraint does not
            loosen the bounds of the others): >= 0 proves the constraint, < 0 means it is violated or
            could not be proven within the limits. Used to accept or reject the moves of single
            spacecraft (ScpSmoother). */
        std::vector<double> certifiedMargins(
            const Trajectory &trajectory, const std::vector<const FormationConstraint *> &constraints) const;
        /** \brief Largest excursion (length, 0 inside) of spacecraft \a i of \a trajectory outside the
            workspace bounds over its whole motion: the points and, exactly, the extreme of every
            coordinate within every step (TrajectoryVerification::maxBoundsViolation, one spacecraft;
            the propagated step ends are checked by verify() as well). */
        double boundsExcursion(const Trajectory &trajectory, unsigned int i) const;

      private:
        /** Fills the certified fields of \a result (see TrajectoryVerification::minMarginCertified). */
        void certify(const Trajectory &trajectory, TrajectoryVerification &result) const;

        std::vector<FormationConstraintPtr> constraints_;
        FormationSnapshot start_, goal_;
        Eigen::Vector3d lower_, upper_;
        unsigned int subSamples_{10};
        CertificationLimits limits_;
    };
}  // namespace ompl_formation

#endif
