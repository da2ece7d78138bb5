#ifndef OMPL_FORMATION_OCP_MINIMUM_TIME_BOUND_
#define OMPL_FORMATION_OCP_MINIMUM_TIME_BOUND_

#include "ompl_formation/ocp/OcpScenario.h"

#include <string>
#include <vector>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Heading-free lower bound on the cost J = sum_k W^k T^k (s for minimum time, Eqs. 4.51,
            4.57) of a problem file, computed from its geometry only.

            Phase k moves the vehicle from its start point p_{k-1} to its end point p_k with ||v|| <=
            V_max (Eq. 4.41), so |p_k - p_{k-1}| <= V_max T^k, and T^k >= T_min^k (Eq. 4.53). Each
            boundary point lies in every region of the phases it belongs to (sensing discs, Eq. 4.52;
            convex areas, Eq. 4.59; a phase boundary whose position is linked belongs to both phases; the
            problem's start and end are the given points, when fixed). Hence, for any feasible trajectory,

                J >= sum_k W^k max(T_min^k, d_k / V_max),

            d_k being the distance between the set of possible start points and the set of possible end
            points of phase k. The bound holds whatever else the problem imposes: obstacles (Eq. A.10),
            V_min, the input bound (4.42) and the end velocities only remove trajectories, and are ignored.
            It is attained only by straight full-speed legs, so it is loose where turns are forced (e.g.
            the sensor problem's end heading).

            d_k is computed as max(0, max_a [min_{t in E} a.t - max_{s in S} a.s]) over unit directions a;
            each direction gives a valid lower bound, and the directions tried (vertex, point and centre
            differences, polygon edge normals, and one per degree) contain the exact maximiser when S and
            E are each a point, a disc or a convex polygon. An intersection of several regions is
            replaced by the minimum of their support functions, which can only lower d_k, so the bound
            stays valid.

            Valid for the problems OcpScenarioLoader builds (planar double integrator, positions first):
            it requires a constant running cost W^k > 0 in every phase, which every file has. */
        class MinimumTimeBound
        {
          public:
            /** \brief Computes the bound for \a scenario. */
            explicit MinimumTimeBound(const OcpScenario &scenario);

            /** \brief False when the bound does not apply (reason() says why); cost() is then 0. */
            bool applicable() const { return applicable_; }
            /** \brief Why the bound does not apply; empty when it does. */
            const std::string &reason() const { return reason_; }
            /** \brief The lower bound on J (units of the cost: s for minimum time). */
            double cost() const { return cost_; }
            /** \brief Per-phase lower bounds max(T_min^k, d_k / V_max) on T^k (s). */
            const std::vector<double> &phaseDurations() const { return durations_; }
            /** \brief Per-phase distances d_k (L). */
            const std::vector<double> &phaseDistances() const { return distances_; }

          private:
            bool applicable_{false};
            std::string reason_;
            double cost_{0.0};
            std::vector<double> durations_, distances_;
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
