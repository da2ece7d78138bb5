#ifndef OMPL_FORMATION_SMOOTHING_SRC_PROGRAM_LP_
#define OMPL_FORMATION_SMOOTHING_SRC_PROGRAM_LP_

#include "SmoothingProgram.h"
#include "ompl_formation/smoothing/SlpSmoother.h"

#include <memory>
#include <vector>

namespace ompl_formation
{
    /** \brief The GLPK adapter of a SmoothingProgram (private to SlpSmoother): the LP of one
        Smoother-Step (seed section 2.2.2, Eqs. 2.28-2.34), the program linearized about its starting
        point x0 and solved for the step d within the program's box (the trust region):
        min grad f(x0) . d subject to gl <= g(x0) + J(x0) d <= gu and xl <= x0 + d <= xu, where a path
        row already below its bound must only not get worse (J d >= 0, the seed's rule), and a start
        outside the workspace may stay where it is. Under CostType::L1 the cost is linear in the
        program's split variables (the seed's a >= |T + dT| of Eqs. 2.30-2.34 as u = p - n), so the LP's
        objective is the cost after the step; under CostType::Quadratic it is its linearization. */
    class ProgramLp
    {
      public:
        /** \brief The LP of \a program (which must outlive it) about its starting point. */
        explicit ProgramLp(SmoothingProgram &program);
        ~ProgramLp();
        ProgramLp(const ProgramLp &) = delete;
        ProgramLp &operator=(const ProgramLp &) = delete;

        /** \brief Solves with \a method; false if GLPK finds no optimum. */
        bool solve(SlpSmoother::LpMethod method);
        /** \brief The cost decrease the LP predicts, -grad f(x0) . d (after solve()). */
        double predictedDecrease() const { return -objectiveValue_; }
        /** \brief x0 + d (after solve()). */
        const std::vector<double> &point() const { return point_; }

      private:
        SmoothingProgram &program_;
        std::vector<double> start_, point_;
        double objectiveValue_{0.0};
        struct Problem;
        std::unique_ptr<Problem> lp_;
    };
}  // namespace ompl_formation

#endif
