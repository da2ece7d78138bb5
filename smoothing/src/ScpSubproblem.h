#ifndef OMPL_FORMATION_SMOOTHING_SRC_SCP_SUBPROBLEM_
#define OMPL_FORMATION_SMOOTHING_SRC_SCP_SUBPROBLEM_

#include "ompl_formation/smoothing/HeldInputDynamics.h"
#include "ompl_formation/smoothing/InteriorPointQp.h"
#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/Trajectory.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace ompl_formation
{
    /** \brief The convex program of one spacecraft in one iteration of ScpSmoother (private): the
        held-input motion of spacecraft i linearized about the current trajectory, with the others held.

        Variables, stage by stage (k = 0..K; stage k < K also holds step k's inputs):
        position r(k), velocity v(k), the attitude change phi(k) (a rotation vector in the inertial
        frame: q(k) = exp(phi(k)) q-bar(k), the left perturbation FormationConstraint's gradients use),
        body rate w(k); force T(k), torque M(k); with the L1 cost their bounds t >= |T|, |M| per axis.
        - Translation is exact: r(k+1) = r + v dt + 1/2 T dt^2, v(k+1) = v + T dt (seed Eq. 2.6).
        - Rotation is the held-input step linearized (Eqs. 2.7-2.8, HeldInputDynamics' exact
          derivatives): phi(k+1) = phi(k) + R(q-bar(k+1)) J_psi (dw, dM) and
          w(k+1) = w-bar(k+1) + J_w (dw, dM), where the step's turn p = p-bar exp(psi) and
          dw = w(k) - w-bar(k), dM = M(k) - M-bar(k).
        - Ends: the first state and rest at the goal are fixed.
        - Trust region: every position control point (r(k) and r(k) + v(k) dt / 2, the middle control
          point of the step's parabola) within positionRegion of its current value per axis, phi(k)
          within attitudeRegion, w(k) within attitudeRegion / dt of its current value.
        - Rows added by the caller on the position control points (addControlPointRow, a . P >= b),
          and on the configuration at a point (addPointRow, g . (dr, phi) >= b).
        - Workspace: every control point inside the bounds (the parabola of a step lies in the hull of
          its three control points, so the whole motion does), or not farther out than now.
        Cost: the smoothing cost of this spacecraft (SmoothingCost). */
    class ScpSubproblem
    {
      public:
        /** \brief The program of spacecraft \a i about \a current (a zoh trajectory, the motion of its
            inputs) ending at rest at \a goalPosition, \a goalAttitude, in the workspace [\a lower,
            \a upper], with trust region \a positionRegion (length) and \a attitudeRegion (rad). */
        ScpSubproblem(const Trajectory &current, unsigned int i, const HeldInputDynamics &integrator,
                      CostType cost, const Eigen::Vector3d &goalPosition,
                      const Eigen::Quaterniond &goalAttitude, const Eigen::Vector3d &lower,
                      const Eigen::Vector3d &upper, double positionRegion, double attitudeRegion);

        /** \brief The row a . P >= b on control point \a point (0: r(k), 1: r(k) + v(k) dt / 2, 2: r(k+1))
            of step \a k. */
        void addControlPointRow(unsigned int k, unsigned int point, const Eigen::Vector3d &a, double b);
        /** \brief The row g . (r(k) - r-bar(k), phi(k)) >= b at point \a k (1..K-1). With \a shortfall > 0
            the row may fall short of b by at most that much, at \a penalty per unit in the cost (an
            elastic row: a margin the current trajectory lacks is recovered as far as the trust region
            allows, and no change stays feasible). */
        void addPointRow(unsigned int k, const Eigen::Matrix<double, 6, 1> &g, double b,
                         double shortfall = 0.0, double penalty = 0.0);

        /** \brief Appends to \a terms the terms (column + \a offset, coefficient) of a . P, P control
            point \a point of step \a k (as in addControlPointRow()), for a row that spans several
            programs (ScpSmoother's clusters). A control point of the fixed ends has no terms: its
            value a . P is returned instead (0 otherwise). */
        double controlPointTerms(unsigned int k, unsigned int point, const Eigen::Vector3d &a, int offset,
                                 std::vector<std::pair<int, double>> &terms) const;
        /** \brief Appends to \a terms the terms (column + \a offset, coefficient) of g . (r(k), phi(k)) at
            point \a k (1..K-1), for a row that spans several programs; returns g . (r-bar(k), 0), so
            that the terms less it are the row of addPointRow(). */
        double pointTerms(unsigned int k, const Eigen::Matrix<double, 6, 1> &g, int offset,
                          std::vector<std::pair<int, double>> &terms) const;
        /** \brief The QP (InteriorPointQp's form), with its stage map: stage k holds the variables of
            point k and step k and the shortfalls of the elastic rows at point k (every inequality row
            touches one stage, the dynamics rows stages k and k+1). */
        InteriorPointQp::Problem problem() const;
        /** \brief The variables of spacecraft i's motion in \a trajectory (same steps): its states,
            phi(k) the rotation vector from the current attitude to its attitude, its inputs, with L1
            their absolute values as bounds; elastic rows' shortfalls 0. */
        Eigen::VectorXd point(const Trajectory &trajectory) const;
        /** \brief The cost of the current trajectory's spacecraft (the QP's value at no change). */
        double currentCost() const { return currentCost_; }
        /** \brief Writes the inputs of solution \a x into spacecraft i of \a trajectory (states not
            propagated). */
        void writeInputs(const Eigen::VectorXd &x, Trajectory &trajectory) const;
        /** \brief The largest use of the trust regions by \a x, as fractions of them: (position control
            points, attitude changes). */
        std::pair<double, double> regionUse(const Eigen::VectorXd &x) const;

      private:
        /** Stage layout: r 0, v 3, phi 6, w 9, T 12, M 15, (L1) tT 18, tM 21. */
        static constexpr int position = 0, velocity = 3, attitude = 6, rate = 9, force = 12, torque = 15,
                             forceBound = 18, torqueBound = 21;
        int var(unsigned int k, int column) const { return static_cast<int>(k) * stride_ + column; }
        void addInequality(const std::vector<std::pair<int, double>> &terms, double upper);
        void addEquality(const std::vector<std::pair<int, double>> &terms, double value);
        /** The terms of control point \a point of step \a k, coordinate \a c, and its current value. */
        std::vector<std::pair<int, double>> controlPoint(unsigned int k, unsigned int point, int c,
                                                         double scale) const;
        double currentControlPoint(unsigned int k, unsigned int point, int c) const;

        const Trajectory &current_;
        unsigned int i_, numSteps_;
        double dt_;
        CostType cost_;
        int stride_, numVariables_;
        double positionRegion_, attitudeRegion_, currentCost_{0.0};
        std::vector<Eigen::Triplet<double>> equalities_, inequalities_;
        std::vector<double> equalityValues_, inequalityBounds_;
        /** The penalties of the elastic rows' shortfall variables (numbered after the stages) and the
            stages they belong to (their rows' points). */
        std::vector<double> shortfallPenalty_;
        std::vector<int> shortfallStage_;
    };
}  // namespace ompl_formation

#endif
