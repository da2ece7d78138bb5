#include "CoverageMap.h"

#include "ompl_formation/common/JsonWriter.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>

namespace ob = ompl::base;

namespace ompl_formation::benchmarks
{
    CoverageMap::CoverageMap(PlaneSetup &setup, const ConnectorRRT &planner)
        : setup_(setup), connector_(planner.makeConnector())
    {
    }

    CoverageMap::Reach CoverageMap::connect(const ob::State *origin, const ob::State *target)
    {
        const auto &si = setup_.getSpaceInformation();
        Reach reach;
        std::vector<ob::State *> branch;
        // As ConnectorRRT::grow: a target on the origin is reached without a call.
        reach.reached = si->distance(origin, target) == 0.0 ||
                        connector_->connect(origin, target, ob::plannerNonTerminatingCondition(), branch);
        const auto *stop =
            (branch.empty() ? origin : branch.back())->as<ob::RealVectorStateSpace::StateType>();
        reach.stopX = stop->values[0];
        reach.stopY = stop->values[1];
        reach.states = branch.size();
        for (ob::State *s : branch)
            si->freeState(s);
        return reach;
    }

    std::vector<CoverageMap::Cell> CoverageMap::compute(
        unsigned int nx, unsigned int ny, const std::function<void(std::size_t, std::size_t)> &progress)
    {
        if (nx < 2 || ny < 2)
            throw ompl::Exception("CoverageMap: the grid needs at least 2 x 2 targets");
        const auto &si = setup_.getSpaceInformation();
        const PlaneScenario &scenario = setup_.getScenario();
        // The setup's own start and goal states, as the planner sees them.
        const ob::State *start = setup_.getProblemDefinition()->getStartState(0);
        const auto *goalState = dynamic_cast<const ob::GoalState *>(setup_.getGoal().get());
        if (start == nullptr || goalState == nullptr)
            throw ompl::Exception("CoverageMap: the setup needs a start state and a goal state");
        const ob::State *goal = goalState->getState();
        ob::ScopedState<> target(si);
        const Eigen::Vector2d lo = scenario.lowerBound, span = scenario.upperBound - scenario.lowerBound;
        std::vector<Cell> cells;
        cells.reserve(static_cast<std::size_t>(nx) * ny);
        for (unsigned int j = 0; j < ny; ++j)
        {
            for (unsigned int i = 0; i < nx; ++i)
            {
                Cell cell;
                cell.i = i;
                cell.j = j;
                cell.x = lo.x() + span.x() * i / (nx - 1);
                cell.y = lo.y() + span.y() * j / (ny - 1);
                target[0] = cell.x;
                target[1] = cell.y;
                cell.valid = si->isValid(target.get());
                // A connector only ever ends on a valid state: an invalid target is unreachable.
                if (cell.valid)
                {
                    cell.fromStart = connect(start, target.get());
                    cell.fromGoal = connect(goal, target.get());
                }
                else
                    cell.fromStart.stopX = cell.fromGoal.stopX = cell.fromStart.stopY = cell.fromGoal.stopY =
                        std::numeric_limits<double>::quiet_NaN();
                cells.push_back(cell);
            }
            if (progress)
                progress(cells.size(), static_cast<std::size_t>(nx) * ny);
        }
        return cells;
    }

    void CoverageMap::writeCsv(std::ostream &out, const std::vector<Cell> &cells,
                               const std::vector<std::pair<std::string, std::string>> &about)
    {
        for (const auto &[key, value] : about)
            out << "# " << key << ": " << value << "\n";
        out << "i,j,x,y,valid,start_reached,start_stop_x,start_stop_y,start_states,"
               "goal_reached,goal_stop_x,goal_stop_y,goal_states\n";
        const auto number = [](double v) { return std::isfinite(v) ? JsonWriter::number(v) : std::string(); };
        for (const Cell &c : cells)
        {
            out << c.i << "," << c.j << "," << number(c.x) << "," << number(c.y) << "," << (c.valid ? 1 : 0);
            for (const Reach *r : {&c.fromStart, &c.fromGoal})
                out << "," << (r->reached ? 1 : 0) << "," << number(r->stopX) << "," << number(r->stopY)
                    << "," << r->states;
            out << "\n";
        }
    }
}  // namespace ompl_formation::benchmarks
