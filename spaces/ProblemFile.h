#ifndef OMPL_FORMATION_SPACES_PROBLEM_FILE_
#define OMPL_FORMATION_SPACES_PROBLEM_FILE_

#include "ompl_formation/spaces/ConstrainedSetup.h"
#include "ompl_formation/spaces/PlaneScenario.h"
#include "ompl_formation/spaces/Scenario.h"
#include "ompl_formation/common/ScenarioError.h"

#include <ompl/base/GenericParam.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace ompl_formation
{
    /** \brief A problem file of either kind (a formation, or `kind: plane` for seed section 3.3),
        read once, for programs that take any file: its planner settings first, so that the caller
        can seed OMPL's generator, then its setup. */
    class ProblemFile
    {
      public:
        /** \brief Reads and checks the file at \a path. \throws ScenarioError */
        static ProblemFile load(const std::string &path);

        /** \brief The formation scenario, or nullptr for a plane file. */
        const Scenario *formation() const { return formation_ ? &*formation_ : nullptr; }

        /** \brief The plane scenario, or nullptr for a formation file. */
        const PlaneScenario *plane() const { return plane_ ? &*plane_ : nullptr; }

        /** \brief The file's optional planner settings. */
        const Scenario::PlannerSettings &plannerSettings() const
        {
            return formation_ ? formation_->planner : plane_->planner;
        }

        /** \brief A FormationSetup or a PlaneSetup of the problem (it may draw random numbers: seed
            first). */
        std::unique_ptr<ConstrainedSetup> makeSetup() const;

        /** \brief The file's `range` and `step` for the parameters of \a params that exist, as strings
            for ParamSet; callers let explicit settings win. */
        std::map<std::string, std::string> plannerDefaults(const ompl::base::ParamSet &params) const;

      private:
        std::optional<Scenario> formation_;
        std::optional<PlaneScenario> plane_;
    };
}  // namespace ompl_formation

#endif
