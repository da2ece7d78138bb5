#ifndef OMPL_FORMATION_SMOOTHING_PATH_SMOOTHING_
#define OMPL_FORMATION_SMOOTHING_PATH_SMOOTHING_

#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/smoothing/Decomposition.h"
#include "ompl_formation/smoothing/SmootherRegistry.h"
#include "ompl_formation/smoothing/SmoothingResult.h"
#include "ompl_formation/smoothing/SpacecraftExchange.h"
#include "ompl_formation/spaces/FormationSetup.h"

#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <optional>
#include <string>

namespace ompl_formation
{
    class TimeParameterization;

    /** \brief From a verified plan of a formation to a verified trajectory: steps 3-4 of the seed's
        Find-Reconfiguration (section 2.2). smooth() time-parameterizes the path as the scenario says
        (TimeParameterization::configure(): its dynamics model, time step or total time, the cost's
        velocity profile), runs the chosen smoother of a SmootherRegistry from it, or none, and returns
        what passed the check.

        The rules when the optimizer's answer does not pass: a smoother falls back to its initial
        trajectory (Smoother::smooth(), SmoothingResult::fallback says why); when that does not pass
        either (the whole-path profile can cut a corner of the path into a constraint), to the plan
        flown on its direct motions (TimeParameterization::computeOnPath(), certified whenever the path
        is), and SmoothingResult::fallback says so. Without a smoother
        (PathSmoothing::none) the answer is the plan itself flown on its direct motions, at rest at
        every waypoint (TimeParameterization::computeOnPath()), checked by the TrajectoryVerifier like
        a smoothed trajectory at the smoothers' acceptance tolerance (Smoother::getAcceptanceTolerance(),
        1e-6). Either way SmoothingResult::feasible is false when nothing passed: there is no
        trajectory to fly. */
    class PathSmoothing
    {
      public:
        /** \brief The choice of no smoother ("none"). */
        static const std::string none;
        /** \brief The choice by the problem ("auto", the default): ScpSmoother ("scp") under the zoh
            model, where it was faster than IpoptSmoother on every formation scenario and as cheap
            within 1% on all but the crossings (docs/smoothing.md, "scp against ipopt");
            IpoptSmoother ("ipopt") under euler (scp is zoh only) and whenever a decomposition is asked
            for (it applies to ipopt). */
        static const std::string automatic;

        /** \brief What to run. */
        struct Options
        {
            /** \brief A name of the registry, none, or automatic; default automatic. */
            std::string smoother{"auto"};
            /** \brief The cost minimized (and the velocity profile of the start); default L1 (Eq. 2.30). */
            CostType cost{CostType::L1};
            /** \brief The smoother's decomposition; default Automatic (its own choice by size and model). */
            Decomposition decomposition{Decomposition::Automatic};
            /** \brief The caller owns its process (SmootherRegistry::Factory); default false. */
            bool ownsProcess{false};
            /** \brief Threads of a smoother of per-spacecraft programs (Smoother::setThreads()); default
                0: one per core. */
            unsigned int threads{0};
            /** \brief The processes it shares them with (Smoother::setExchange()); default null: none. */
            SpacecraftExchangePtr exchange;
        };

        /** \brief Progress lines ("smoothing with ipopt (L1 cost)", every 10th iteration, the outcome). */
        using Log = std::function<void(const std::string &line)>;

        /** \brief Smoothing of paths of \a setup with \a options, the smoothers of \a registry (both must
            outlive this object); automatic is resolved here (getSmoother()). \throws
            std::invalid_argument naming the accepted names if options.smoother is neither a name of
            \a registry, none nor automatic. */
        PathSmoothing(const FormationSetup &setup, Options options,
                      const SmootherRegistry &registry = SmootherRegistry::standard());

        /** \brief The smoother run (automatic resolved), or none. */
        const std::string &getSmoother() const { return options_.smoother; }

        /** \brief Where progress lines go; default nowhere. */
        void setLog(Log log) { log_ = std::move(log); }

        /** \brief Smooths \a path (a verified plan of the setup, at least two waypoints): see the class.
            The result is also kept for summarize(). */
        SmoothingResult smooth(const ompl::geometric::PathGeometric &path);

        /** \brief The options. */
        const Options &getOptions() const { return options_; }

        /** \brief The decomposition the smoother used in the last smooth() (Automatic resolved); empty
            before smooth() and without a smoother. */
        const std::optional<Decomposition> &usedDecomposition() const { return used_; }

        /** \brief The last smooth()'s result; empty before. */
        const std::optional<SmoothingResult> &lastResult() const { return result_; }

        /** \brief Writes the smoothing members of a run summary into the open object of \a json: "smoother",
            "cost" ("l1", "quadratic"), "decomposition" ("joint", "spacecraft" or null), "dynamics"
            ("zoh", "euler": the trajectory's DynamicsModel::name(), null before smooth()), then the last
            result's costs, margins (length units), times (s), outcome, status, fallback, iterations,
            feasibility, step count and time step (s), all null before smooth(). */
        void summarize(JsonWriter &json) const;

      private:
        void log(const std::string &line) const;
        /** Replaces an unverified \a result by \a path flown on its direct motions when that passes. */
        void fallBackToPlan(const ompl::geometric::PathGeometric &path,
                            const TimeParameterization &parameterization, SmoothingResult &result) const;

        const FormationSetup &setup_;
        Options options_;
        const SmootherRegistry &registry_;
        Log log_;
        std::string dynamics_;
        std::optional<Decomposition> used_;
        std::optional<SmoothingResult> result_;
    };
}  // namespace ompl_formation

#endif
