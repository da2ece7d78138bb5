#ifndef OMPL_FORMATION_SMOOTHING_SMOOTHER_REGISTRY_
#define OMPL_FORMATION_SMOOTHING_SMOOTHER_REGISTRY_

#include "ompl_formation/smoothing/Smoother.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Smoothers by name, beside PlannerRegistry: what command lines and PathSmoothing choose
        from. Each entry is a name, a one-line description (for --help) and a factory.

        Adding a smoother to the programs is one entry in standard() (smoothing/src/SmootherRegistry.cpp):
        \code
        registry.add("scp", "sequential convex programming (...)",
                     [](const FormationSetup &setup, bool) { return std::make_unique<ScpSmoother>(setup); });
        \endcode
        formation-plan's --smoother then accepts it and its --help lists it; the cost type, the
        decomposition and the progress callback are set by the caller through the Smoother interface. */
    class SmootherRegistry
    {
      public:
        /** \brief Makes a smoother for \a setup. \a ownsProcess: the caller is a program that owns its
            process, so the smoother may change process-wide state for speed (as
            IpoptSmoother::SolverOptions::retainHeap does); a library host passes false. */
        using Factory =
            std::function<std::unique_ptr<Smoother>(const FormationSetup &setup, bool ownsProcess)>;

        /** \brief An empty registry. */
        SmootherRegistry() = default;

        /** \brief Adds or replaces smoother \a name (lower case letters, digits, '-' or '_'; not "none",
            which PathSmoothing reserves for no smoother) described by \a description.
            \throws std::invalid_argument on another name or an empty factory. */
        void add(const std::string &name, std::string description, Factory factory);

        /** \brief Whether \a name is known. */
        bool has(const std::string &name) const;

        /** \brief The known names, sorted. */
        std::vector<std::string> names() const;

        /** \brief The description of \a name. \throws std::invalid_argument naming the known smoothers if
            \a name is unknown. */
        const std::string &description(const std::string &name) const;

        /** \brief A new smoother \a name for \a setup (see Factory for \a ownsProcess), with its own
            defaults. \throws std::invalid_argument naming the known smoothers if \a name is unknown. */
        std::unique_ptr<Smoother> allocate(const std::string &name, const FormationSetup &setup,
                                           bool ownsProcess = false) const;

        /** \brief The project's smoothers: "ipopt" (IpoptSmoother) and "slp" (SlpSmoother). */
        static const SmootherRegistry &standard();

      private:
        struct Entry
        {
            std::string description;
            Factory factory;
        };
        const Entry &entry(const std::string &name) const;

        std::map<std::string, Entry> entries_;
    };
}  // namespace ompl_formation

#endif
