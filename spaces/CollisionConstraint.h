#ifndef OMPL_FORMATION_SPACES_COLLISION_CONSTRAINT_
#define OMPL_FORMATION_SPACES_COLLISION_CONSTRAINT_

#include "ompl_formation/spaces/FormationConstraint.h"

namespace ompl_formation
{
    /** \brief Collision avoidance between spacecraft i and j, seed Eq. 2.10: ||r_i - r_j|| >= R.

        Margin ||r_i - r_j|| - R (true) or ||r_i - r_j|| - R (1 + s) (safe, s the safety margin).
        Along a direct motion the distance changes at most at the rate ||d(r_j - r_i)/dt||. */
    class CollisionConstraint : public FormationConstraint
    {
      public:
        /** \brief Constraint between spacecraft \a i and \a j (i != j) with radius \a radius >= 0
            (length units) and safety fraction \a safety >= 0; \a names name the two spacecraft. */
        CollisionConstraint(unsigned int i, unsigned int j, double radius, double safety, std::string names);

        std::string name() const override;
        double margin(const FormationSnapshot &snapshot, ConstraintLimit limit) const override;
        void gradient(const FormationSnapshot &snapshot, AttitudeCoordinates coordinates,
                      std::vector<GradientEntry> &out, std::size_t offset) const override;
        double rateBound(const FormationMotion &motion) const override;
        double stepBound(const FormationSnapshot &snapshot, const std::vector<double> &translation,
                         const std::vector<double> &rotation) const override;
        double safetyGap() const override { return safeRadius_ - radius_; }
        /** \brief The safe radius R (1 + s): both margins are at least ||r_i - r_j|| - R (1 + s). */
        double screeningDistance() const override { return safeRadius_; }
        std::vector<unsigned int> spacecraft() const override { return {i_, j_}; }

      private:
        unsigned int i_, j_;
        double radius_, safeRadius_;
        std::string names_;
    };
}  // namespace ompl_formation

#endif
