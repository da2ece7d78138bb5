#ifndef OMPL_FORMATION_SPACES_FORMATION_CONSTRAINT_MODEL_
#define OMPL_FORMATION_SPACES_FORMATION_CONSTRAINT_MODEL_

#include "ompl_formation/spaces/ConstraintModel.h"
#include "ompl_formation/spaces/FormationConstraint.h"
#include "ompl_formation/spaces/FormationStateSpace.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace ompl_formation
{
    /** \brief The ConstraintModel of a formation: a list of FormationConstraint on a
        FormationStateSpace, with the tangent chart of AttitudeCoordinates::RotationVector
        (6 coordinates per spacecraft: d r_i, then an inertial rotation vector, q <- exp(d theta) q).

        Screening (issue 19): constraints with a finite FormationConstraint::screeningDistance() D
        (collisions, D = R (1 + s)) are indexed by their pair and evaluated by nearConstraints(),
        motionConstraints() and smallestMargin() only for the pairs a SpatialGrid finds within D plus
        what the query can add; every other constraint is always evaluated. A pair left out has
        margin >= ||r_i - r_j|| - D, and the grid leaves out only pairs far enough for the query's
        bound to hold (docs/constraints.md, "Screening"), so the answers are those of the full
        evaluation in time about N plus the close pairs.

        A connector step asks several screens about nearby states (nearConstraints() at the step's
        start, smallestMargin() of the candidate and its corrections, motionConstraints() of the
        motion): nearConstraints() keeps, per thread, the close pairs of its boxes grown by each
        spacecraft's translation, and a later screen whose boxes all lie inside those covers takes
        its pairs from that list (a pair closer than the query's reach has covers closer still)
        instead of building a grid; a query outside them builds its own grid as before. */
    class FormationConstraintModel : public ConstraintModel
    {
      public:
        /** \brief Model of \a constraints on \a space. */
        FormationConstraintModel(FormationStateSpacePtr space,
                                 std::vector<FormationConstraintPtr> constraints);

        /** \brief The formation's space. */
        const FormationStateSpacePtr &getSpace() const { return space_; }

        /** \brief Constraint \a k. */
        const FormationConstraint &getConstraint(std::size_t k) const { return *constraints_[k]; }

        /** \brief All constraints, in index order. */
        const std::vector<FormationConstraintPtr> &getConstraints() const { return constraints_; }

        std::size_t numConstraints() const override { return constraints_.size(); }
        std::size_t tangentDimension() const override { return 6 * space_->getNumSpacecraft(); }
        bool isRotational(std::size_t c) const override { return c % 6 >= 3; }
        std::string constraintName(std::size_t k) const override { return constraints_[k]->name(); }
        void margins(const ompl::base::State *state, ConstraintLimit limit,
                     Eigen::Ref<Eigen::VectorXd> out) const override;
        void gradient(const ompl::base::State *state, std::size_t k,
                      std::vector<GradientEntry> &out) const override;
        void rateBounds(const ompl::base::State *from, const ompl::base::State *to,
                        Eigen::Ref<Eigen::VectorXd> out) const override;
        void stepBounds(const ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &box,
                        Eigen::Ref<Eigen::VectorXd> out) const override;
        double safetyGap(std::size_t k) const override { return constraints_[k]->safetyGap(); }
        void retract(const ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &dx,
                     ompl::base::State *out) const override;
        void localCoordinates(const ompl::base::State *from, const ompl::base::State *to,
                              Eigen::Ref<Eigen::VectorXd> dx) const override;

        void nearConstraints(const ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &box,
                             double reach, ConstraintLimit limit,
                             std::vector<NearConstraint> &out) const override;
        void motionConstraints(const ompl::base::State *from, const ompl::base::State *to, double reach,
                               ConstraintLimit limit, std::vector<std::size_t> &out) const override;
        void marginsOf(const ompl::base::State *state, ConstraintLimit limit,
                       const std::vector<std::size_t> &indices,
                       Eigen::Ref<Eigen::VectorXd> out) const override;
        void rateBoundsOf(const ompl::base::State *from, const ompl::base::State *to,
                          const std::vector<std::size_t> &indices,
                          Eigen::Ref<Eigen::VectorXd> out) const override;
        void gradientsOf(const ompl::base::State *state, const std::vector<std::size_t> &indices,
                         std::vector<GradientEntry> &entries,
                         std::vector<std::size_t> &offsets) const override;
        double smallestMargin(const ompl::base::State *state, ConstraintLimit limit,
                              std::size_t *which = nullptr) const override;

        /** \brief The constraints evaluated whatever the distances (no finite screening distance),
            in index order. */
        const std::vector<std::size_t> &getUnscreened() const { return unscreened_; }

        /** \brief Margins on a snapshot, for code that has no OMPL state (the smoother). */
        void margins(const FormationSnapshot &snapshot, ConstraintLimit limit,
                     Eigen::Ref<Eigen::VectorXd> out) const;

      private:
        /** \brief The direct motion from \a from to \a to (a per-thread scratch). */
        const FormationMotion &motionOf(const ompl::base::State *from, const ompl::base::State *to) const;

        /** \brief Calls \a f(k) for every screened constraint k of the pairs whose boxes (one per
            spacecraft) a SpatialGrid finds closer than \a reach. */
        template <typename F>
        void forClosePairs(const std::vector<Eigen::AlignedBox3d> &boxes, double reach, F &&f) const;

        /** \brief Calls \a f(k) for every screened constraint k of the pair (i, j), i < j. */
        template <typename F>
        void forPairConstraints(unsigned int i, unsigned int j, F &&f) const;

        /** \brief Keeps (per thread) the screen of a connector step: the close pairs of the step's
            boxes, each grown by its spacecraft's translation, within \a reach plus the largest
            translation; later screens whose boxes lie inside use it instead of a grid. */
        void keepScreen(double reach) const;

        FormationStateSpacePtr space_;
        std::vector<FormationConstraintPtr> constraints_;
        /** \brief Constraints without a finite screening distance. */
        std::vector<std::size_t> unscreened_;
        /** \brief The screened constraints by pair, CSR: for spacecraft i, entries pairStart_[i] to
            pairStart_[i + 1] - 1 of pairPartner_ (j > i, ascending) and pairConstraint_ (k). */
        std::vector<std::size_t> pairStart_, pairConstraint_;
        std::vector<unsigned int> pairPartner_;
        /** \brief Largest screening distance (0 without screened constraints). */
        double maxScreeningDistance_{0.0};
        /** \brief This model's number for the per-thread kept screen (copies share it: same pairs). */
        std::uint64_t screenId_{0};
    };
}  // namespace ompl_formation

#endif
