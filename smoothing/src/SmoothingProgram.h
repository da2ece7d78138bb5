#ifndef OMPL_FORMATION_SMOOTHING_SRC_SMOOTHING_PROGRAM_
#define OMPL_FORMATION_SMOOTHING_SRC_SMOOTHING_PROGRAM_

#include "StepInputs.h"
#include "ompl_formation/smoothing/DiscreteDynamics.h"
#include "ompl_formation/smoothing/HeldInputDynamics.h"
#include "ompl_formation/smoothing/Smoother.h"

#include <array>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ompl_formation
{
    /** \brief The smoothing problem as a sparse nonlinear program that knows no solver (private; the
        shape of ocp/'s transcription): variable layout, bounds, the dynamics rows, the path-constraint
        rows, the cost, and their first and second derivatives with their sparsity. IpoptSmoothingNlp
        hands it to Ipopt; ProgramLp linearizes it into the LPs of the seed's SLP (section 2.2.2). It
        optimizes the spacecraft of a Scope (all of them for the joint problem, one for the seed's
        per-spacecraft decomposition), the others staying as in the initial trajectory. Variable x[(k F + s) B
       + c] for the s-th free spacecraft (F of them), k = 0..K: c = 0..2 r(k), c = 3..6 q(k) (x, y, z, w);
       with the trajectory's model
        - EulerDynamics (B = 7): nothing else per point; the inputs are the functions of r and q of
          Eqs. 2.22-2.25, and the model rows are |q|^2 = 1 at the free points k = 2..K-1;
        - ZohDynamics (direct multiple shooting of Eq. 2.18): c = 7..9 r-dot(k), 10..12 w(k), and for the
          quadratic cost 13..15 M(k) (B = 16; for L1, B = 13 and M(k) = p - n of its split variables).
          The force is T(k) = (r-dot(k+1) - r-dot(k)) / dt, exact for a held force, and the model rows
          are, per step k < K and free spacecraft, r(k+1) - r(k) - dt (r-dot(k) + r-dot(k+1)) / 2
          (exact, linear), q(k+1) - q(k) * p(w(k), M(k)) and w(k+1) - w'(w(k), M(k)) with p, w' the turn
          and rate of HeldInputDynamics (first derivatives exact; Hessian blocks by central
          differences of these exact first derivatives, hessian()); then per free spacecraft vec(conj(goal)
       q(K)) = 0. The free points are k = 1..K-1 (k = 0 and K at rest at the ends; q(K) is free, held by the
       terminal rows). For the L1 cost then, per (k < K, s) and input component u (T(k), then M(k)), its
       positive and negative parts p, n >= 0. Rows: the model rows, the safe margins of the Scope's (step,
        constraint) pairs, then (L1) u - p + n = 0 for every input component; the L1 cost is
        dt sum (p + n). */
    class SmoothingProgram
    {
      public:
        /** \brief One path constraint row: constraint \a constraint (index) at point \a step. */
        struct PathRow
        {
            unsigned int step, constraint;

            /** Order by step, then constraint: the order of every Scope's rows. */
            bool operator<(const PathRow &other) const
            {
                return step < other.step || (step == other.step && constraint < other.constraint);
            }
        };

        /** \brief The first point of \a trajectory the NLP moves: 2 with EulerDynamics (r(1) = r(0) and
            q(1) = q(0) are rest at the start), 1 with ZohDynamics (the states at 0 are the rest). */
        static unsigned int firstFreeStep(const Trajectory &trajectory);

        /** \brief Indices of the \a constraints that involve one of the spacecraft \a free
            (increasing). */
        static std::vector<unsigned int> involving(const std::vector<unsigned int> &free,
                                                   const std::vector<FormationConstraintPtr> &constraints);

        /** \brief What is optimized: the spacecraft \a free (indices, increasing), the path
            constraint rows enforced (each must involve a free spacecraft) and a box around the initial
            trajectory: each position coordinate within \a positionBox (length) and each quaternion
            component within \a quaternionBox of its initial value at every free point (infinite: none). */
        struct Scope
        {
            std::vector<unsigned int> free;
            std::vector<PathRow> rows;
            double positionBox{std::numeric_limits<double>::infinity()};
            double quaternionBox{std::numeric_limits<double>::infinity()};

            /** \brief The spacecraft \a free (increasing), every constraint that involves one of them at
                every free point of \a trajectory (firstFreeStep() .. K-1; all spacecraft: the whole NLP). */
            static Scope unscreened(std::vector<unsigned int> free, const Trajectory &trajectory,
                                    const std::vector<FormationConstraintPtr> &constraints);
            /** \brief The spacecraft \a free (increasing) inside the box (\a positionBox, \a quaternionBox)
                around \a center, the others fixed, with only the rows that can become active in it:
                constraint c (involving a free spacecraft) at point k is left out when its safe margin at
                \a center exceeds c.stepBound() for moves of sqrt(3) positionBox and turns of
                4 asin(min(1, quaternionBox)) (the largest turn between unit quaternions 2 quaternionBox
                apart) of the free spacecraft, plus \a slack. Inside the box a left-out constraint
                therefore stays met. */
            static Scope screened(const Trajectory &center,
                                  const std::vector<FormationConstraintPtr> &constraints,
                                  std::vector<unsigned int> free, double positionBox, double quaternionBox,
                                  double slack);
        };

        /** \brief The multipliers of a solution, to warm-start (Ipopt's warm_start_init_point) an NLP over
            the same free spacecraft with the same cost: per variable its lower and upper bound
            multipliers, per row of the unit and split rows, per path row (ordered) its multiplier. */
        struct Duals
        {
            std::vector<double> lowerBound, upperBound, model, split;
            std::vector<PathRow> rows;
            std::vector<double> path;

            bool empty() const { return lowerBound.empty(); }
        };

        /** \brief One nonzero of the constraint Jacobian or of the lower triangle of the Hessian. */
        struct Entry
        {
            int row, col;
        };

        /** \brief The program of smoothing \a initial (its model decides the layout) under
            \a constraints in the workspace [\a lower, \a upper] with \a cost, over \a scope. */
        SmoothingProgram(const Trajectory &initial, const std::vector<FormationConstraintPtr> &constraints,
                         const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, CostType cost,
                         Scope scope);

        /** \brief Number of variables. */
        std::size_t numVariables() const { return numVariables_; }
        /** \brief Number of rows: the model rows, the path rows (Scope order), the L1 split rows. */
        std::size_t numRows() const { return numRows_; }
        /** \brief Number of model rows (they come first). */
        std::size_t numModelRows() const { return modelRows_; }
        /** \brief The path rows, in their row order (after the model rows). */
        const std::vector<PathRow> &pathRows() const { return rows_; }
        /** \brief Whether the cost is L1 (linear in the split variables, which then have rows). */
        CostType cost() const { return cost_; }

        /** \brief Variable bounds and row bounds (each array sized as above); +-infinity where there is
            none. Rows: equalities for the model and split rows, margin >= 0 for the path rows. */
        void bounds(double *xLower, double *xUpper, double *gLower, double *gUpper) const;
        /** \brief The initial trajectory as a point; the L1 split variables get p - n = u with
            min(p, n) = \a splitOffset (an interior-point start wants them off their bound). */
        void startingPoint(double *x, double splitOffset) const;
        /** \brief The cost at \a x (dt-weighted L1 or squared inputs); false if not finite. */
        bool cost(const double *x, double &value);
        /** \brief Its gradient (numVariables() values). */
        void costGradient(const double *x, double *gradient);
        /** \brief The row values at \a x (numRows()); false if one is not finite. */
        bool rows(const double *x, double *g);
        /** \brief The nonzeros of the row Jacobian, in the order jacobian() fills them. */
        const std::vector<Entry> &jacobianEntries() const { return entries_; }
        /** \brief The Jacobian's values at \a x, in the order of jacobianEntries(). */
        void jacobian(const double *x, double *values);
        /** \brief The nonzeros of the lower triangle of the Hessian of the Lagrangian (built on first use:
            the LPs never need it). */
        const std::vector<Entry> &hessianEntries();
        /** \brief The Hessian of objFactor f + lambda . g at \a x in the order of hessianEntries(): exact
            where the terms are quadratic (|q|^2, the quadratic cost), else central differences (step
            1e-5) of the exact first derivatives (the rotation step, the constraint margins), so its
            error is O(1e-10) relative, not zero. */
        void hessian(const double *x, double objFactor, const double *lambda, double *values);

        /** \brief The trajectory of point \a x: its states, then (ZohDynamics) the propagation of its
            inputs with the last two steps re-chosen to end at rest at the goal, so it is exactly the
            motion its inputs produce whatever defects the solver left; (Euler) rebuilt from r and q. */
        Trajectory trajectoryAt(const double *x) const;
        /** \brief Whether some free variable of \a x is on the Scope's box (within 1e-6 of its size): if
            not, the box did not restrict it. */
        bool onBox(const double *x) const;
        /** \brief The largest move of a free position or quaternion component of \a x from the start,
            as a fraction of its box (0 without a box). */
        double boxUse(const double *x) const;
        /** \brief The multipliers from solution \a x's bound multipliers \a zLower, \a zUpper and row
            multipliers \a lambda. */
        Duals multipliers(const double *zLower, const double *zUpper, const double *lambda) const;
        /** \brief Whether \a duals are multipliers of a program of this layout (same spacecraft, cost
            and model rows). */
        bool fits(const Duals &duals) const;
        /** \brief Writes \a duals into a solver's arrays (the path rows they lack at 0); false, and
            nothing written, if they do not fit this program (other spacecraft, or the other cost). */
        bool writeMultipliers(const Duals &duals, double *zLower, double *zUpper, double *lambda) const;

      private:
        /** Force and torque of step k of one spacecraft with their derivatives. */
        using Inputs = StepInputs;

        /** A dense symmetric block of the Hessian of the Lagrangian: its variables and, for local
            a >= b, the slot of entry (a, b) in the value array at a (a + 1) / 2 + b. */
        struct HessianBlock
        {
            std::vector<std::size_t> vars;
            std::vector<std::size_t> slots;
        };

        /** Variable c of the s-th free spacecraft at point k. */
        std::size_t var(unsigned int k, unsigned int s, unsigned int c) const
        {
            return (static_cast<std::size_t>(k) * numFree_ + s) * stride_ + c;
        }
        /** ZohDynamics: the first of the layout's state and input columns (torque: quadratic cost only). */
        static constexpr unsigned int velocityColumn = 7, rateColumn = 10, torqueColumn = 13;
        /** ZohDynamics: the held force and torque of step k < K of the s-th free spacecraft. */
        Eigen::Vector3d forceAt(const double *x, unsigned int k, unsigned int s) const;
        Eigen::Vector3d torqueAt(const double *x, unsigned int k, unsigned int s) const;
        /** ZohDynamics: the variables of M(k) with the sign M takes them with (M, or p and n). */
        std::vector<std::pair<std::size_t, double>> torqueVariables(unsigned int k, unsigned int s,
                                                                    unsigned int c) const;
        /** The variables p and n of input component c (0..2 force, 3..5 torque) of step k, u = p - n. */
        std::size_t positivePart(unsigned int k, unsigned int s, unsigned int c) const
        {
            return splitBase_ + ((static_cast<std::size_t>(k) * numFree_ + s) * 6 + c) * 2;
        }
        std::size_t negativePart(unsigned int k, unsigned int s, unsigned int c) const
        {
            return positivePart(k, s, c) + 1;
        }
        /** Position of spacecraft i (free or not) at point k. */
        Eigen::Vector3d position(const double *x, unsigned int k, unsigned int i) const
        {
            if (slot_[i] < 0)
                return start_.at(k, i).position;
            return Eigen::Map<const Eigen::Vector3d>(x + var(k, static_cast<unsigned int>(slot_[i]), 0));
        }
        /** Quaternion (x y z w) of spacecraft i (free or not) at point k. */
        Eigen::Vector4d quaternion(const double *x, unsigned int k, unsigned int i) const
        {
            if (slot_[i] < 0)
                return start_.at(k, i).attitude.coeffs();
            return Eigen::Map<const Eigen::Vector4d>(x + var(k, static_cast<unsigned int>(slot_[i]), 3));
        }
        /** The free spacecraft among those of \a constraint. */
        std::vector<unsigned int> freeInvolved(const FormationConstraint &constraint) const;

        /** Recomputes the cached snapshots and inputs if \a x differs from the cached point. */
        void update(const double *x);
        Inputs computeInputs(const double *x, unsigned int k, unsigned int i) const;
        /** Builds the Jacobian structure (row order as documented above). */
        void buildStructure();
        /** Builds the Hessian blocks: per (k, i) the quaternions and positions its inputs depend on,
            per (free k, constraint) the variables of the constraint's spacecraft at k. */
        void buildHessianStructure();
        /** Slot of each Hessian entry (row, col) made so far, at key row * numVariables_ + col. */
        using EntrySlots = std::unordered_map<std::size_t, std::size_t>;
        /** The block of \a vars; its entries already in \a slots share their slot. */
        HessianBlock makeBlock(std::vector<std::size_t> vars, EntrySlots &slots);
        /** Adds \a weight times the local Hessian, by central differences of \a gradient (local
            variables -> local gradient), into \a values at \a block's slots. */
        template <typename Gradient>
        void addDifferencedHessian(const HessianBlock &block, double weight, Gradient gradient,
                                   double *values);
        /** d margin / d (the \a coordinates, codes 7 i + c in increasing order, of the free spacecraft
            at the snapshot's step); the fixed spacecraft's entries are dropped. */
        void localGradient(const FormationConstraint &constraint, const FormationSnapshot &snapshot,
                           const std::vector<unsigned int> &coordinates, double *out);
        /** The variables of path row r, in the order of its constraint's constraintCoordinates_. */
        std::vector<std::size_t> rowVariables(std::size_t r) const;
        bool isFree(unsigned int k) const { return k >= firstFree_ && k < numSteps_; }
        /** ZohDynamics: the rotation of step k of the s-th free spacecraft from the variables at work_
            (or the cached one when its rate and torque are those of the cache). */
        HeldInputDynamics::Rotation rotation(const double *x, unsigned int k, unsigned int s) const;
        /** ZohDynamics: the model rows' parts of the problem (see the class doc). */
        void buildZohStructure(int &row);
        void zohRows(const double *x, double *g, std::size_t &row) const;
        /** ZohDynamics: the terminal rows of the s-th free spacecraft, vec(conj(goal) * q(K)) = these rows
            times q(K). */
        Eigen::Matrix<double, 3, 4> goalRows(unsigned int s) const;
        void zohJacobian(const double *x, double *values, std::size_t &e) const;
        void zohHessian(const double *x, double objFactor, const double *lambda, double *values);

        const Trajectory &initial_;
        const std::vector<FormationConstraintPtr> &constraints_;
        Eigen::Vector3d lower_, upper_;
        CostType cost_;
        std::vector<unsigned int> free_;
        std::vector<PathRow> rows_;
        /** Per spacecraft: its position in free_, or -1 if it is fixed. */
        std::vector<int> slot_;
        /** Per constraint with a row: freeInvolved() of it. */
        std::vector<std::vector<unsigned int>> constraintInvolved_;
        /** Per constraint with a row: the codes 7 i + c of the free coordinates its gradient uses. */
        std::vector<std::vector<unsigned int>> constraintCoordinates_;
        unsigned int numSpacecraft_, numFree_, numSteps_;
        double dt_;
        /** Whether the trajectory's model is ZohDynamics, its integrator, and the layout's stride. */
        bool zoh_;
        HeldInputDynamics integrator_;
        unsigned int stride_, firstFree_;
        std::size_t splitBase_, numVariables_{0}, numRows_{0};
        /** The model rows come first: |q|^2 = 1 (Euler) or the step defects (zoh). */
        std::size_t modelRows_{0};
        std::vector<Entry> entries_;
        std::vector<Entry> hessianEntries_;
        std::vector<HessianBlock> inputBlocks_, positionBlocks_, pathBlocks_, rotationBlocks_;
        /** ZohDynamics: per rotation block, its first 7 local variables (q, w) and then, per torque
            component, the block positions and signs of the variables of M (see torqueVariables()). */
        std::vector<std::array<std::vector<std::pair<std::size_t, double>>, 10>> rotationExpansion_;
        std::vector<double> work_;
        // Cache of the last point.
        std::vector<double> cachedX_;
        std::vector<FormationSnapshot> snapshots_;
        std::vector<Inputs> inputs_;
        /** ZohDynamics: per (k < K, s) the rotation of the cached point, with derivatives. */
        std::vector<HeldInputDynamics::Rotation> rotations_;
        std::vector<GradientEntry> scratch_;
        /** The initial trajectory with the fixed spacecraft's states (and, Euler, rest at the start). */
        Trajectory start_;
        double positionBox_, quaternionBox_;
    };
}  // namespace ompl_formation

#endif
