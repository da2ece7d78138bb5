#include "ompl_formation/planners/PlannerRegistry.h"

#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/ParamRange.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_formation
{
    namespace
    {
        template <class P>
        PlannerRegistry::Allocator of()
        {
            return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }

        std::string joined(const std::vector<std::string> &names)
        {
            std::string s;
            for (const auto &n : names)
                s += (s.empty() ? "" : ", ") + n;
            return s;
        }
    }  // namespace

    PlannerRegistry::PlannerRegistry()
    {
        // OMPL.app's config names first, then OMPL's own class names where they differ (aliases). Left
        // out: the informed planners (BITstar, ABITstar, AITstar, InformedRRTstar, SORRTstar), whose
        // path-length sampler takes only RealVector, SE2 and SE3; XXL, TSRRT, VFRRT, QRRT, Thunder and
        // Lightning, which need a decomposition, task space, vector field, quotient spaces or an
        // experience database; pRRT, pSBL, CForest and AnytimePathShortening (OMPL.app's aps), which
        // run planners or checks in several threads at once (an exact aps solution failed
        // re-certification); LazyLBTRRT, which fails an assertion of OMPL 1.5's LPAstarOnGraph
        // ("v != source_->getId()") on a formation (docs/benchmarking.md).
        add("connectorrrt", of<ConnectorRRT>());
        add("rrtconnect", of<og::RRTConnect>());
        add("rrt", of<og::RRT>());
        add("rrtstar", of<og::RRTstar>());
        add("rrtsharp", of<og::RRTsharp>());
        add("rrtxstatic", of<og::RRTXstatic>());
        add("lazyrrt", of<og::LazyRRT>());
        add("lbtrrt", of<og::LBTRRT>());
        add("bitrrt", of<og::BiTRRT>());
        add("trrt", of<og::TRRT>());
        add("rlrt", of<og::RLRT>());
        add("birlrt", of<og::BiRLRT>());
        add("kpiece", of<og::KPIECE1>());
        add("bkpiece", of<og::BKPIECE1>());
        add("lbkpiece", of<og::LBKPIECE1>());
        add("stride", of<og::STRIDE>());
        add("est", of<og::EST>());
        add("biest", of<og::BiEST>());
        add("projest", of<og::ProjEST>());
        add("sbl", of<og::SBL>());
        add("pdst", of<og::PDST>());
        add("prm", of<og::PRM>());
        add("prmstar", of<og::PRMstar>());
        add("lazyprm", of<og::LazyPRM>());
        add("lazyprmstar", of<og::LazyPRMstar>());
        add("spars", of<og::SPARS>());
        add("spars2", of<og::SPARStwo>());
        add("fmt", of<og::FMT>());
        add("bfmt", of<og::BFMT>());
        add("sst", of<og::SST>());
        alias("kpiece1", "kpiece");
        alias("bkpiece1", "bkpiece");
        alias("lbkpiece1", "lbkpiece");
        alias("sparstwo", "spars2");
    }

    std::string PlannerRegistry::key(const std::string &name)
    {
        std::string k = name;
        std::transform(k.begin(), k.end(), k.begin(), [](unsigned char c) { return std::tolower(c); });
        return k;
    }

    void PlannerRegistry::add(const std::string &name, Allocator allocator)
    {
        aliases_.erase(key(name));
        allocators_[key(name)] = std::move(allocator);
    }

    void PlannerRegistry::alias(const std::string &name, const std::string &target)
    {
        if (!has(target))
            throw ompl::Exception("PlannerRegistry: alias '" + name + "' of unknown planner '" + target +
                                  "'");
        aliases_[key(name)] = resolve(target);
    }

    std::string PlannerRegistry::resolve(const std::string &name) const
    {
        const auto it = aliases_.find(key(name));
        return it == aliases_.end() ? key(name) : it->second;
    }

    bool PlannerRegistry::has(const std::string &name) const
    {
        return allocators_.count(resolve(name)) != 0;
    }

    std::vector<std::string> PlannerRegistry::names() const
    {
        std::vector<std::string> n;
        for (const auto &entry : allocators_)
            n.push_back(entry.first);
        return n;
    }

    ob::PlannerPtr PlannerRegistry::allocate(const std::string &name, const ob::SpaceInformationPtr &si,
                                             const std::map<std::string, std::string> &params) const
    {
        const auto it = allocators_.find(resolve(name));
        if (it == allocators_.end())
            throw ompl::Exception("unknown planner '" + name + "'; expected one of: " + joined(names()) +
                                  " (any case; also " + joined(aliasNames()) + ")");
        ob::PlannerPtr planner = it->second(si);
        for (const auto &p : params)
        {
            if (!planner->params().hasParam(p.first))
            {
                std::vector<std::string> known;
                planner->params().getParamNames(known);
                throw ompl::Exception("planner '" + name + "' has no parameter '" + p.first +
                                      "'; expected one of: " + joined(known));
            }
            // The declared range first: OMPL's own conversion wraps "-1", truncates "1e3" and reports
            // "abc" without the parameter's name.
            const std::string error =
                ParamRange(planner->params()[p.first].getRangeSuggestion()).check(p.second);
            if (!error.empty())
                throw ompl::Exception("planner '" + name + "': parameter '" + p.first + "': " + error);
            if (!planner->params().setParam(p.first, p.second))
                throw ompl::Exception("planner '" + name + "': invalid value '" + p.second +
                                      "' for parameter '" + p.first + "'");
        }
        return planner;
    }

    std::vector<std::string> PlannerRegistry::aliasNames() const
    {
        std::vector<std::string> n;
        for (const auto &entry : aliases_)
            n.push_back(entry.first);
        return n;
    }

    const PlannerRegistry &PlannerRegistry::standard()
    {
        static const PlannerRegistry registry;
        return registry;
    }
}  // namespace ompl_formation
