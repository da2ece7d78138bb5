#include "benchmark/SolutionPathSaver.h"

#include "ompl_formation/common/AtomicFile.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include <stdexcept>
#include <utility>

namespace ompl_formation::apps
{
    SolutionPathSaver::SolutionPathSaver(const std::string &mode, std::string prefix)
        : prefix_(std::move(prefix))
    {
        if (mode == "none")
            mode_ = Mode::none;
        else if (mode == "all")
            mode_ = Mode::all;
        else if (mode == "shortest")
            mode_ = Mode::shortest;
        else
            throw std::invalid_argument("save_paths: expected none, all or shortest, got '" + mode + "'");
    }

    std::string SolutionPathSaver::save(const ompl::base::PlannerPtr &planner, unsigned long seed)
    {
        const auto &pdef = planner->getProblemDefinition();
        if (mode_ == Mode::none || !pdef || !pdef->hasSolution())
            return "";
        const auto *path =
            dynamic_cast<const ompl::geometric::PathGeometric *>(pdef->getSolutionPath().get());
        if (path == nullptr)
            return "";
        std::string file;
        if (mode_ == Mode::all)
            file = prefix_ + "." + planner->getName() + ".seed" + std::to_string(seed) + ".path";
        else
        {
            if (!pdef->hasExactSolution())
                return "";
            const double length = path->length();
            const auto it = shortest_.find(planner->getName());
            if (it != shortest_.end() && it->second <= length)
                return "";
            shortest_[planner->getName()] = length;
            file = prefix_ + "." + planner->getName() + ".shortest.path";
        }
        // Written whole or not at all: an interrupted campaign never leaves half a path.
        AtomicFile out(file);
        path->printAsMatrix(out.stream());
        out.commit();
        ++written_;
        return file;
    }
}  // namespace ompl_formation::apps
