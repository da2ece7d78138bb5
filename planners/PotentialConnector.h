#ifndef OMPL_FORMATION_PLANNERS_POTENTIAL_CONNECTOR_
#define OMPL_FORMATION_PLANNERS_POTENTIAL_CONNECTOR_

#include "ompl_formation/planners/LocalConnector.h"
#include "ompl_formation/planners/PolytopeProjection.h"

namespace ompl_formation
{
    /** \brief Potential-Extend (seed section 3.2.1, Fig. 3.2): each step solves

            min over dx of || W (dx - delta) ||^2
            subject to  g_k(x) + grad g_k(x)^T dx >= beta_k   (the safe margins, linearized),

        then scales dx down to the step limits |dx_c| <= step (lengths) or angularStep (angles),
        which keeps it feasible because dx = 0 is (a convex set holding 0 and dx holds the segment
        between them) and keeps it a descent direction of the distance. Here delta = the tangent vector from x
       to the target, W = diag(1 for lengths, Ka for angles) (the seed's d(x1, x2) = ||x1 - x2|| + K angle(q1,
       q2) with K = 0.1, Eq. 3.5), and beta_k a small buffer against the curvature of the constraints. Only
       constraints that one step can reach enter the program (ConstraintModel::nearConstraints, which
       finds them without evaluating the far pairs), in memory and time linear in their number
       (PolytopeProjection's blocks). The step is
       accepted only if the new state is valid and the motion to it is certified; a step that curvature took
       out of the safe set is first pulled back by a few Newton corrections (the same program with delta = 0),
       and a step still rejected is halved (twice at most). The branch slides along the constraint boundaries
       and stops at the target or where it cannot bring the weighted distance down. */
    class PotentialConnector : public LocalConnector
    {
      public:
        /** \brief See LocalConnector. Defaults: step 0.5 (length units), angular step 0.15 rad,
            Ka 0.1. */
        PotentialConnector(ompl::base::SpaceInformationPtr si, ConstraintModelPtr model);

        std::string getName() const override { return "potential"; }

        bool connect(const ompl::base::State *from, const ompl::base::State *target,
                     const ompl::base::PlannerTerminationCondition &ptc,
                     std::vector<ompl::base::State *> &branch) override;

        /** \brief Step limit epsilon of the length coordinates (> 0; default 0.5). */
        void setStep(double step) { step_ = step; }
        /** \brief See setStep(). */
        double getStep() const { return step_; }
        /** \brief Step limit of the angle coordinates, rad (> 0; default 0.15). */
        void setAngularStep(double step) { angularStep_ = step; }
        /** \brief See setAngularStep(). */
        double getAngularStep() const { return angularStep_; }
        /** \brief Weight K of angles against lengths in the step's objective (>= 0; default 0.1,
            seed Eq. 3.5); not the space's Ka. */
        void setAngleWeight(double weight) { angleWeight_ = weight; }
        /** \brief See setAngleWeight(). */
        double getAngleWeight() const { return angleWeight_; }

      private:
        /** \brief The multipliers of a step program by constraint index (rows ascending), the warm
            start of the next one. */
        struct Multipliers
        {
            std::vector<std::size_t> rows;
            Eigen::VectorXd values;
        };

        /** \brief Computes the step dx from \a x toward tangent vector \a delta within \a scale times
            the step limits, warm-started from and updating \a last; polls \a ptc. */
        void solveStep(const ompl::base::State *x, const Eigen::VectorXd &delta, double scale,
                       Eigen::VectorXd &dx, Multipliers &last,
                       const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Newton corrector: moves \a state back into the safe set with the smallest steps
            that restore the linearized margins; returns whether it is there. */
        bool correct(ompl::base::State *state, double scale,
                     const ompl::base::PlannerTerminationCondition &ptc);

        double step_{0.5}, angularStep_{0.15}, angleWeight_{0.1};
        PolytopeProjection projection_;
        std::vector<PolytopeProjection::HalfSpace> halfSpaces_;
        std::vector<NearConstraint> near_;
        std::vector<GradientEntry> gradients_;
        std::vector<std::size_t> offsets_;
        /** \brief Constraint index of each half-space, and the multipliers of the last predictor and
            corrector steps (their warm starts). */
        std::vector<std::size_t> rows_;
        Multipliers predictorMultipliers_, correctorMultipliers_;
        Eigen::VectorXd rowMultipliers_, weights_, dense_;
    };
}  // namespace ompl_formation

#endif
