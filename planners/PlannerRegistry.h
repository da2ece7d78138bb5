#ifndef OMPL_FORMATION_PLANNERS_PLANNER_REGISTRY_
#define OMPL_FORMATION_PLANNERS_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Geometric planners by name, for command lines and benchmark configs: OMPL.app's config
        names (lower case: "rrtconnect", "kpiece", "prmstar", "spars2", "aps", ...) and OMPL's class
        names ("RRTConnect", "KPIECE1", "SPARStwo", ...), in any case. Holds every OMPL 1.5 geometric
        planner that runs on a FormationStateSpace without further set-up (docs/benchmarking.md lists
        them and the ones left out) and any planner added with add(). */
    class PlannerRegistry
    {
      public:
        /** \brief Allocates a planner for a space. */
        using Allocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        /** \brief A registry with OMPL's geometric planners and ConnectorRRT. */
        PlannerRegistry();

        /** \brief Adds or replaces planner \a name (compared in lower case). */
        void add(const std::string &name, Allocator allocator);

        /** \brief Makes \a name another name of the known planner \a target. \throws ompl::Exception
            if \a target is unknown. */
        void alias(const std::string &name, const std::string &target);

        /** \brief Whether \a name (any case, or an alias) is known. */
        bool has(const std::string &name) const;

        /** \brief The registry name \a name stands for (lower case, aliases resolved). */
        std::string resolve(const std::string &name) const;

        /** \brief The known names, lower case and sorted (without aliases). */
        std::vector<std::string> names() const;

        /** \brief The aliases, lower case and sorted. */
        std::vector<std::string> aliasNames() const;

        /** \brief Allocates planner \a name on \a si and sets \a params through its ParamSet
            (MoveIt-style string map), each value first checked against the parameter's range string
            (ParamRange). \throws ompl::Exception naming the unknown planner or parameter, with the
            accepted names, or the parameter, its value and what was expected. */
        ompl::base::PlannerPtr allocate(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                        const std::map<std::string, std::string> &params = {}) const;

        /** \brief The registry shared by the apps, with every planner of the project registered. */
        static const PlannerRegistry &standard();

      private:
        /** \brief \a name in lower case. */
        static std::string key(const std::string &name);

        std::map<std::string, Allocator> allocators_;
        std::map<std::string, std::string> aliases_;
    };
}  // namespace ompl_formation

#endif
