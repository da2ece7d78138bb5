#include "ompl_formation/spaces/ProblemFile.h"

#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/spaces/PlaneSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

namespace ompl_formation
{
    ProblemFile ProblemFile::load(const std::string &path)
    {
        ProblemFile file;
        if (ScenarioLoader::kindOf(path) == "plane")
            file.plane_ = ScenarioLoader::loadPlane(path);
        else
            file.formation_ = ScenarioLoader::load(path);
        return file;
    }

    std::unique_ptr<ConstrainedSetup> ProblemFile::makeSetup() const
    {
        if (plane_)
            return std::make_unique<PlaneSetup>(*plane_);
        return std::make_unique<FormationSetup>(*formation_);
    }

    std::map<std::string, std::string> ProblemFile::plannerDefaults(const ompl::base::ParamSet &params) const
    {
        std::map<std::string, std::string> defaults;
        const auto fill = [&](const char *name, const std::optional<double> &value)
        {
            if (value && params.hasParam(name))
                defaults[name] = JsonWriter::number(*value);
        };
        fill("range", plannerSettings().range);
        fill("step", plannerSettings().step);
        return defaults;
    }
}  // namespace ompl_formation
