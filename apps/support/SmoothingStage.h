#ifndef OMPL_FORMATION_APPS_SUPPORT_SMOOTHING_STAGE_
#define OMPL_FORMATION_APPS_SUPPORT_SMOOTHING_STAGE_

#include "ProgressLog.h"

#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/smoothing/SmoothingResult.h"
#include "ompl_formation/spaces/FormationSetup.h"

#include <optional>
#include <string>

namespace ompl_formation::apps
{
    /** \brief formation-plan's second stage (seed Find-Reconfiguration, steps 3-4): time-parameterize
        the verified plan, smooth it, verify it, write trajectory.csv and trajectory.json. */
    class SmoothingStage
    {
      public:
        /** \brief Smoother \a smoother ("ipopt", "slp" or "none") with cost \a cost ("l1" or
            "quadratic") and \a decomposition ("joint", "spacecraft": the seed's sweeps, or "" for the
            smoother's default: joint for Ipopt, per spacecraft for SLP).
            \throws std::invalid_argument on other names. */
        SmoothingStage(std::string smoother, const std::string &cost, std::string decomposition = "");

        /** \brief Runs on \a path of \a setup, printing progress to \a log, writing trajectory.csv and
            trajectory.json into \a dir. With the smoother "none" the trajectory is
            TimeParameterization::computeOnPath()'s (the plan itself, rest at every waypoint), checked by
            TrajectoryVerifier like a smoothed one. Returns false if no trajectory passed verification
            (no trajectory file is written then). */
        bool run(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                 const std::string &dir, const ProgressLog &log);

        /** \brief Adds the smoothing fields of summary.json, among them "dynamics" ("zoh" or "euler":
            the trajectory's DynamicsModel::name(); null before run()). */
        void summarize(JsonWriter &json) const;

      private:
        std::string smoother_;
        CostType cost_;
        std::string decomposition_;
        std::string dynamics_;
        std::optional<SmoothingResult> result_;
    };
}  // namespace ompl_formation::apps

#endif
