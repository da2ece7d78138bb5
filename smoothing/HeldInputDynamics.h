#ifndef OMPL_FORMATION_SMOOTHING_HELD_INPUT_DYNAMICS_
#define OMPL_FORMATION_SMOOTHING_HELD_INPUT_DYNAMICS_

#include <Eigen/Core>

namespace ompl_formation
{
    /** \brief The exact step of the `zoh` dynamics model, seed Eq. 2.18: the propagation of Eqs. 2.6-2.8
        over a time tau with the force T and the body torque M held constant.

        Translation is in closed form (unit mass, Eq. 2.6): r + v tau + 1/2 T tau^2, v + T tau.
        Rotation has none: the body-frame turn p(t) (q(t) = q(0) * p(t), p(0) = identity, so that
        dp/dt = 1/2 p * [w; 0], Eq. 2.7) and the body rate w(t) (Eq. 2.8) are integrated together by the
        classical fourth-order Runge-Kutta method with getSubsteps() fixed steps per time step, and the
        turn is normalized at the end. The first derivatives with respect to (w(0), M) are those of this
        discrete scheme itself (forward-mode automatic differentiation), so an optimizer sees the exact
        Jacobian of the function it is given. Quaternions are (x, y, z, w), scalar last, as in Eq. 2.9. */
    class HeldInputDynamics
    {
      public:
        /** \brief Derivatives of a rotation step with respect to (w(0), M). */
        using TurnJacobian = Eigen::Matrix<double, 4, 6>;
        /** \brief See TurnJacobian. */
        using RateJacobian = Eigen::Matrix<double, 3, 6>;

        /** \brief The result of rotate(). */
        struct Rotation
        {
            /** \brief Unit body-frame turn p(tau): q(tau) = q(0) * p. */
            Eigen::Vector4d turn{0.0, 0.0, 0.0, 1.0};
            /** \brief Body rate w(tau), rad/s. */
            Eigen::Vector3d rate{Eigen::Vector3d::Zero()};
            /** \brief d turn / d (w(0), M) (filled when asked for). */
            TurnJacobian dTurn{TurnJacobian::Zero()};
            /** \brief d rate / d (w(0), M) (filled when asked for). */
            RateJacobian dRate{RateJacobian::Zero()};
        };

        /** \brief Integrator with \a substeps >= 1 Runge-Kutta steps per time step (default 10: at 0.25 rad
            per time step with a non-spherical inertia it is within 1e-9 rad of a 1000-step integration,
            tests/smoothing/HeldInputDynamicsTest.cpp; the error falls as the fifth power of the turn per
            Runge-Kutta step, see errorBound()). \throws std::invalid_argument on 0. */
        explicit HeldInputDynamics(unsigned int substeps = 10);

        /** \brief An allowance (rad) for this integrator's error over a time step in which the body
            turns by at most \a turn rad: 0.01 (turn / n)^4 turn with n = getSubsteps(), three times the
            error measured at 0.25 rad (1.2e-9 with 8 steps), and at least 1e-9. */
        double errorBound(double turn) const;

        /** \brief See the constructor. */
        unsigned int getSubsteps() const { return substeps_; }

        /** \brief Translation over \a tau s under the held force \a force (Eq. 2.6, unit mass). */
        static void translate(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                              const Eigen::Vector3d &force, double tau, Eigen::Vector3d &positionOut,
                              Eigen::Vector3d &velocityOut);

        /** \brief Rotation over \a tau s (0 <= tau <= \a timeStep) of a body of inertia \a inertia from
            rate \a rate under the held body torque \a torque (Eqs. 2.7-2.8). A part tau of a time step
            \a timeStep uses ceil(getSubsteps() tau / timeStep) Runge-Kutta steps, so that the motion
            between two points is sampled as finely as the step itself is integrated. With
            \a derivatives, fills Rotation::dTurn and Rotation::dRate. */
        Rotation rotate(const Eigen::Matrix3d &inertia, const Eigen::Vector3d &rate,
                        const Eigen::Vector3d &torque, double tau, double timeStep,
                        bool derivatives = false) const;

        /** \brief The quaternion product a * b (Hamilton, scalar last; the body turn b applied after
            the attitude a), with d(a * b)/da and d(a * b)/db when asked for. */
        static Eigen::Vector4d compose(const Eigen::Vector4d &a, const Eigen::Vector4d &b,
                                       Eigen::Matrix4d *da = nullptr, Eigen::Matrix4d *db = nullptr);

        /** \brief A bound of the body rate's norm over a step of \a tau s from rate \a rate under the
            held torque \a torque: the angular momentum h = J w changes as dh/dt = M - w x h, so
            |h(t)| <= |h(0)| + |M| t, and |w| <= |h| / lambda_min(J). */
        static double rateBound(const Eigen::Matrix3d &inertia, const Eigen::Vector3d &rate,
                                const Eigen::Vector3d &torque, double tau);

      private:
        unsigned int substeps_;
    };
}  // namespace ompl_formation

#endif
