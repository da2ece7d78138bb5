#include "ompl_formation/smoothing/HeldInputDynamics.h"

#include "ompl_formation/smoothing/DiscreteDynamics.h"

#include <unsupported/Eigen/AutoDiff>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;

        template <typename S>
        using Vec3 = Eigen::Matrix<S, 3, 1>;
        template <typename S>
        using Vec4 = Eigen::Matrix<S, 4, 1>;

        /** The right-hand side of Eqs. 2.7-2.8 for the body turn p and the rate w. */
        template <typename S>
        void rates(const Eigen::Matrix3d &inertia, const Eigen::Matrix3d &inverse, const Vec4<S> &p,
                   const Vec3<S> &w, const Vec3<S> &torque, Vec4<S> &dp, Vec3<S> &dw)
        {
            // 1/2 Omega(w) p, Eq. 2.9.
            dp(0) = 0.5 * (w(2) * p(1) - w(1) * p(2) + w(0) * p(3));
            dp(1) = 0.5 * (-w(2) * p(0) + w(0) * p(2) + w(1) * p(3));
            dp(2) = 0.5 * (w(1) * p(0) - w(0) * p(1) + w(2) * p(3));
            dp(3) = 0.5 * (-w(0) * p(0) - w(1) * p(1) - w(2) * p(2));
            Vec3<S> h;
            for (int r = 0; r < 3; ++r)
                h(r) = inertia(r, 0) * w(0) + inertia(r, 1) * w(1) + inertia(r, 2) * w(2);
            const Vec3<S> net = torque - w.cross(h);
            for (int r = 0; r < 3; ++r)
                dw(r) = inverse(r, 0) * net(0) + inverse(r, 1) * net(1) + inverse(r, 2) * net(2);
        }

        /** Classical RK4 over \a tau in \a steps equal steps from p = identity, w = \a rate. */
        template <typename S>
        void integrate(const Eigen::Matrix3d &inertia, const Vec3<S> &rate, const Vec3<S> &torque, double tau,
                       unsigned int steps, Vec4<S> &p, Vec3<S> &w)
        {
            const Eigen::Matrix3d inverse = inertia.inverse();
            p = Vec4<S>(S(0.0), S(0.0), S(0.0), S(1.0));
            w = rate;
            const double h = tau / steps;
            Vec4<S> k1p, k2p, k3p, k4p;
            Vec3<S> k1w, k2w, k3w, k4w;
            for (unsigned int n = 0; n < steps; ++n)
            {
                rates<S>(inertia, inverse, p, w, torque, k1p, k1w);
                rates<S>(inertia, inverse, Vec4<S>(p + (0.5 * h) * k1p), Vec3<S>(w + (0.5 * h) * k1w), torque,
                         k2p, k2w);
                rates<S>(inertia, inverse, Vec4<S>(p + (0.5 * h) * k2p), Vec3<S>(w + (0.5 * h) * k2w), torque,
                         k3p, k3w);
                rates<S>(inertia, inverse, Vec4<S>(p + h * k3p), Vec3<S>(w + h * k3w), torque, k4p, k4w);
                p += (h / 6.0) * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
                w += (h / 6.0) * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
            }
            // RK4 keeps |p| = 1 only to O(h^5); the turn is a rotation, so it is normalized.
            using std::sqrt;
            const S norm = sqrt(p.squaredNorm());
            p /= norm;
        }
    }  // namespace

    HeldInputDynamics::HeldInputDynamics(unsigned int substeps) : substeps_(substeps)
    {
        if (substeps_ < 1)
            throw std::invalid_argument("HeldInputDynamics: at least one Runge-Kutta step is needed");
    }

    double HeldInputDynamics::errorBound(double turn) const
    {
        const double perStep = turn / substeps_;
        return std::max(1e-9, 0.01 * perStep * perStep * perStep * perStep * turn);
    }

    void HeldInputDynamics::translate(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                                      const Eigen::Vector3d &force, double tau, Eigen::Vector3d &positionOut,
                                      Eigen::Vector3d &velocityOut)
    {
        positionOut = position + tau * velocity + (0.5 * tau * tau) * force;
        velocityOut = velocity + tau * force;
    }

    HeldInputDynamics::Rotation HeldInputDynamics::rotate(const Eigen::Matrix3d &inertia,
                                                          const Eigen::Vector3d &rate,
                                                          const Eigen::Vector3d &torque, double tau,
                                                          double timeStep, bool derivatives) const
    {
        Rotation out;
        if (!(tau > 0.0))
        {
            out.rate = rate;
            if (derivatives)
                out.dRate.leftCols<3>().setIdentity();
            return out;
        }
        const double fraction = timeStep > 0.0 ? std::min(1.0, tau / timeStep) : 1.0;
        // The small tolerance keeps a whole step from rounding up to one Runge-Kutta step more.
        const auto steps = static_cast<unsigned int>(std::max(1.0, std::ceil(substeps_ * fraction - 1e-9)));
        if (!derivatives)
        {
            Eigen::Vector4d p;
            Eigen::Vector3d w;
            integrate<double>(inertia, rate, torque, tau, steps, p, w);
            out.turn = p;
            out.rate = w;
            return out;
        }
        Vec3<Dual> w0, m;
        for (int c = 0; c < 3; ++c)
        {
            w0(c) = Dual(rate(c), 6, c);
            m(c) = Dual(torque(c), 6, 3 + c);
        }
        Vec4<Dual> p;
        Vec3<Dual> w;
        integrate<Dual>(inertia, w0, m, tau, steps, p, w);
        for (int r = 0; r < 4; ++r)
        {
            out.turn(r) = p(r).value();
            out.dTurn.row(r) = p(r).derivatives().transpose();
        }
        for (int r = 0; r < 3; ++r)
        {
            out.rate(r) = w(r).value();
            out.dRate.row(r) = w(r).derivatives().transpose();
        }
        return out;
    }

    Eigen::Vector4d HeldInputDynamics::compose(const Eigen::Vector4d &a, const Eigen::Vector4d &b,
                                               Eigen::Matrix4d *da, Eigen::Matrix4d *db)
    {
        // a * b = L(a) b = R(b) a, with (x, y, z, w) ordering; L(a) is Q(a) of Eq. 2.25.
        const Eigen::Matrix4d left = DiscreteDynamics::rateMatrix(a);
        Eigen::Matrix4d right;
        right << b(3), b(2), -b(1), b(0),  //
            -b(2), b(3), b(0), b(1),       //
            b(1), -b(0), b(3), b(2),       //
            -b(0), -b(1), -b(2), b(3);
        if (da)
            *da = right;
        if (db)
            *db = left;
        return left * b;
    }

    double HeldInputDynamics::rateBound(const Eigen::Matrix3d &inertia, const Eigen::Vector3d &rate,
                                        const Eigen::Vector3d &torque, double tau)
    {
        const double smallest = inertia.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff();
        return ((inertia * rate).norm() + torque.norm() * std::abs(tau)) / smallest;
    }
}  // namespace ompl_formation
