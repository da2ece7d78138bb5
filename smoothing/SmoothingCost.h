#ifndef OMPL_FORMATION_SMOOTHING_SMOOTHING_COST_
#define OMPL_FORMATION_SMOOTHING_SMOOTHING_COST_

#include "ompl_formation/smoothing/Trajectory.h"

#include <string>

namespace ompl_formation
{
    /** \brief Which cost the smoother minimizes. */
    enum class CostType
    {
        /** The seed's fuel cost, Eq. 2.30: dt sum_k sum_i |T_i(k)|_1 + |M_i(k)|_1, with |.|_1 the sum of
            absolute components (per-axis thrusters; linear-programming form of Eqs. 2.32-2.34). */
        L1,
        /** The quadratic variant of section 2.4.1, Eq. 2.35: dt sum_k sum_i |T_i(k)|^2 + |M_i(k)|^2. */
        Quadratic
    };

    /** \brief "l1" or "quadratic". */
    std::string costTypeName(CostType type);

    /** \brief Parses "l1" or "quadratic". \throws std::invalid_argument otherwise. */
    CostType parseCostType(const std::string &name);

    /** \brief The discrete costs of the smoother and a lower bound for them. */
    class SmoothingCost
    {
      public:
        /** \brief The cost \a type of \a trajectory (inputs of steps 0..K-1; step K has none). */
        static double evaluate(const Trajectory &trajectory, CostType type);
        /** \brief The part of evaluate() of spacecraft \a i alone. */
        static double evaluate(const Trajectory &trajectory, unsigned int i, CostType type);
        /** \brief The term of one sample's inputs, before the factor dt: |T|_1 + |M|_1 (L1) or
            |T|^2 + |M|^2 (quadratic). */
        static double inputTerm(const SpacecraftSample &sample, CostType type);

        /** \brief A lower bound of the cost \a type over every trajectory with the same K, dt, inertia
            and end configurations as \a trajectory, rest to rest, whatever the path constraints
            (they only raise the cost). Per spacecraft, with D = r(K) - r(0), theta the eigen-axis angle
            from q(0) to q(K), and velocity slots k = 1..K-1 (r(1) = r(0), r-dot(K) = 0):
            - L1: 2 |D|_1 / ((K-1) dt) for the translation, plus for the rotation when J = j I
              2 j theta / ((K-1) dt) under ZohDynamics, 4 j sin(theta / (2 (K-1))) / dt under EulerDynamics;
            - quadratic: 12 |D|^2 / (dt^3 K (K^2 - 1)) for the translation, plus for the rotation when
              J = j I 12 j^2 theta^2 / (dt^3 K (K^2 - 1)) (zoh) or 12 j^2 (2 sin(theta/2))^2 / (...) (euler).
            The same bounds hold for both models' translations (under zoh D = dt sum_{k=1..K-1} v(k) too).
            The translation terms are attained by straight lines (constant speed for L1, parabolic
            speed for the quadratic cost); derivation in docs/smoothing.md. Rotation terms are dropped
            (bound stays valid) when J is not a multiple of the identity. */
        static double lowerBound(const Trajectory &trajectory, CostType type);
    };
}  // namespace ompl_formation

#endif
