#include "ompl_formation/smoothing/SmootherRegistry.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"

#include <cassert>
#include <stdexcept>

namespace ompl_formation
{
    void SmootherRegistry::add(const std::string &name, std::string description, Factory factory)
    {
        const bool wellFormed =
            !name.empty() &&
            name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") == std::string::npos;
        if (!wellFormed || name == "none")
            throw std::invalid_argument(
                "SmootherRegistry: expected a name of lower case letters, digits, '-' "
                "or '_' other than 'none', got '" +
                name + "'");
        if (!factory)
            throw std::invalid_argument("SmootherRegistry: smoother '" + name + "' needs a factory");
        entries_[name] = Entry{std::move(description), std::move(factory)};
    }

    bool SmootherRegistry::has(const std::string &name) const
    {
        return entries_.count(name) != 0;
    }

    std::vector<std::string> SmootherRegistry::names() const
    {
        std::vector<std::string> out;
        for (const auto &entry : entries_)
            out.push_back(entry.first);
        return out;
    }

    const SmootherRegistry::Entry &SmootherRegistry::entry(const std::string &name) const
    {
        const auto it = entries_.find(name);
        if (it == entries_.end())
        {
            std::string known;
            for (const auto &e : entries_)
                known += (known.empty() ? "" : ", ") + e.first;
            throw std::invalid_argument("unknown smoother '" + name + "': expected one of " +
                                        (known.empty() ? std::string("(none registered)") : known));
        }
        return it->second;
    }

    const std::string &SmootherRegistry::description(const std::string &name) const
    {
        return entry(name).description;
    }

    std::unique_ptr<Smoother> SmootherRegistry::allocate(const std::string &name, const FormationSetup &setup,
                                                         bool ownsProcess) const
    {
        std::unique_ptr<Smoother> smoother = entry(name).factory(setup, ownsProcess);
        assert(smoother != nullptr && "a SmootherRegistry factory returned no smoother");
        return smoother;
    }

    const SmootherRegistry &SmootherRegistry::standard()
    {
        static const SmootherRegistry registry = []
        {
            SmootherRegistry r;
            r.add("ipopt",
                  "Ipopt on the seed's NLP (Eqs. 2.30-2.35): one joint program, or the per-spacecraft sweeps",
                  [](const FormationSetup &setup, bool ownsProcess)
                  {
                      auto ipopt = std::make_unique<IpoptSmoother>(setup);
                      IpoptSmoother::SolverOptions solver = ipopt->getSolverOptions();
                      solver.retainHeap = ownsProcess;  // SolverOptions::retainHeap: a program opts in
                      ipopt->setSolverOptions(solver);
                      return ipopt;
                  });
            r.add("slp", "the seed's sequential linear programs (section 2.2.2, GLPK)",
                  [](const FormationSetup &setup, bool) { return std::make_unique<SlpSmoother>(setup); });
            r.add("scp",
                  "sequential convex programs, one per spacecraft, all at once (zoh; collisions proven "
                  "between the points by construction)",
                  [](const FormationSetup &setup, bool) { return std::make_unique<ScpSmoother>(setup); });
            return r;
        }();
        return registry;
    }
}  // namespace ompl_formation
