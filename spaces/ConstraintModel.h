#ifndef OMPL_FORMATION_SPACES_CONSTRAINT_MODEL_
#define OMPL_FORMATION_SPACES_CONSTRAINT_MODEL_

#include <ompl/base/State.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Which limit a margin is measured against. */
    enum class ConstraintLimit
    {
        /** The limit made stricter by the safety margin (seed 2.2.2); used for state validity. */
        Safe,
        /** The constraint as the problem states it; certified along motions. */
        True
    };

    /** \brief One non-zero entry of a sparse gradient: d(margin)/d(coordinate \a index). */
    struct GradientEntry
    {
        /** \brief Index of the tangent coordinate. */
        std::size_t index;
        /** \brief Partial derivative. */
        double value;
    };

    /** \brief A constraint kept by ConstraintModel::nearConstraints(), with what margins() and
        stepBounds() give for it. */
    struct NearConstraint
    {
        /** \brief Index of the constraint. */
        std::size_t index;
        /** \brief Its margin at the state (against the limit asked for). */
        double margin;
        /** \brief Its step bound for the box asked for. */
        double bound;
    };

    /** \brief The path constraints of a planning problem, as planners and smoothers see them, without
        knowing what the state describes (spacecraft, or a point in the plane for section 3.3).

        Sign convention: a margin is > 0 where the constraint holds with room to spare, 0 on its
        boundary and < 0 where it is violated. Every margin has an analytic gradient with respect to
        a local tangent chart of dimension tangentDimension(): x (+) dx = retract(x, dx).

        Implementations are const and thread-safe. */
    class ConstraintModel
    {
      public:
        virtual ~ConstraintModel() = default;

        /** \brief Number of scalar constraints. */
        virtual std::size_t numConstraints() const = 0;

        /** \brief Dimension of the tangent chart (6N for N spacecraft, 2 in the plane). */
        virtual std::size_t tangentDimension() const = 0;

        /** \brief Whether tangent coordinate \a c is an angle (rad) rather than a length; local
            methods weigh and bound the two kinds separately. Default: none is. */
        virtual bool isRotational(std::size_t c) const;

        /** \brief A human-readable name of constraint \a k, for reports and error messages. */
        virtual std::string constraintName(std::size_t k) const = 0;

        /** \brief Writes every margin at \a state into \a out (size numConstraints()). */
        virtual void margins(const ompl::base::State *state, ConstraintLimit limit,
                             Eigen::Ref<Eigen::VectorXd> out) const = 0;

        /** \brief Appends the sparse gradient of margin \a k at \a state, in tangent coordinates, to
            \a out. The gradient is the same for both limits. */
        virtual void gradient(const ompl::base::State *state, std::size_t k,
                              std::vector<GradientEntry> &out) const = 0;

        /** \brief For the direct motion from \a from to \a to (the space's interpolate(), t in
            [0, 1]), writes into \a out an upper bound of |d margin_k / dt| valid on the whole motion. */
        virtual void rateBounds(const ompl::base::State *from, const ompl::base::State *to,
                                Eigen::Ref<Eigen::VectorXd> out) const = 0;

        /** \brief For every perturbation dx with |dx_c| <= box_c for each tangent coordinate c, writes
            into \a out a bound of |margin_k(x (+) dx) - margin_k(x)|, so that a local method can skip
            the constraints that one step cannot reach. The default is +infinity (screen nothing). */
        virtual void stepBounds(const ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &box,
                                Eigen::Ref<Eigen::VectorXd> out) const;

        /** \brief Writes into \a out (cleared first), in increasing index order, every constraint k with
            margin_k(\a state, \a limit) < bound_k + \a reach, where bound_k is stepBounds()'s bound for
            \a box, with its margin and bound: the constraints that a perturbation within the box
            can bring below \a reach (a zero box: the margins below \a reach). Exactly the set the
            two full evaluations select, so local methods screen with it. The default evaluates
            every constraint; FormationConstraintModel finds the close pairs on a grid in time
            about N plus the close pairs (docs/constraints.md). */
        virtual void nearConstraints(const ompl::base::State *state,
                                     const Eigen::Ref<const Eigen::VectorXd> &box, double reach,
                                     ConstraintLimit limit, std::vector<NearConstraint> &out) const;

        /** \brief Writes into \a out (cleared first), in increasing index order, a set of constraints
            that holds every k whose \a limit margin can be below \a reach somewhere on the direct
            motion from \a from to \a to (the space's interpolate()): the margins of those left out
            stay >= \a reach on the whole motion, so a certifier need only step through the others.
            The default keeps every constraint. */
        virtual void motionConstraints(const ompl::base::State *from, const ompl::base::State *to,
                                       double reach, ConstraintLimit limit,
                                       std::vector<std::size_t> &out) const;

        /** \brief Writes the margins of the constraints \a indices (in that order) at \a state into
            \a out (size indices.size()). The default evaluates all and picks. */
        virtual void marginsOf(const ompl::base::State *state, ConstraintLimit limit,
                               const std::vector<std::size_t> &indices,
                               Eigen::Ref<Eigen::VectorXd> out) const;

        /** \brief rateBounds() of the constraints \a indices (in that order) into \a out. The default
            evaluates all and picks. */
        virtual void rateBoundsOf(const ompl::base::State *from, const ompl::base::State *to,
                                  const std::vector<std::size_t> &indices,
                                  Eigen::Ref<Eigen::VectorXd> out) const;

        /** \brief The gradients of the constraints \a indices at one \a state: gradient r's entries
            are entries[offsets[r]] to entries[offsets[r + 1] - 1] (both vectors are cleared first;
            offsets gets indices.size() + 1 values). The default calls gradient() per constraint. */
        virtual void gradientsOf(const ompl::base::State *state, const std::vector<std::size_t> &indices,
                                 std::vector<GradientEntry> &entries,
                                 std::vector<std::size_t> &offsets) const;

        /** \brief True margin minus safe margin of constraint \a k (>= 0, constant). */
        virtual double safetyGap(std::size_t k) const = 0;

        /** \brief out = x (+) dx: moves \a state by the tangent vector \a dx. \a out may alias \a state. */
        virtual void retract(const ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &dx,
                             ompl::base::State *out) const = 0;

        /** \brief The tangent vector dx with from (+) dx = to (exact on each factor of the chart). */
        virtual void localCoordinates(const ompl::base::State *from, const ompl::base::State *to,
                                      Eigen::Ref<Eigen::VectorXd> dx) const = 0;

        /** \brief Smallest \a limit margin at \a state, and the index of the constraint attaining it
            (the lowest such index; numConstraints() and +infinity where there are none). Exact;
            FormationConstraintModel finds it without evaluating the far pairs. */
        virtual double smallestMargin(const ompl::base::State *state, ConstraintLimit limit,
                                      std::size_t *which = nullptr) const;
    };

    /** \brief Shared pointer to a ConstraintModel. */
    using ConstraintModelPtr = std::shared_ptr<const ConstraintModel>;
}  // namespace ompl_formation

#endif
