#include "ompl_formation/common/ScenarioError.h"

namespace ompl_formation
{
    namespace
    {
        std::string format(const std::string &file, int line, const std::string &field,
                           const std::string &message)
        {
            std::string s = file;
            if (line > 0)
                s += ":" + std::to_string(line);
            s += ": ";
            if (!field.empty())
                s += "field '" + field + "': ";
            return s + message;
        }
    }  // namespace

    ScenarioError::ScenarioError(const std::string &file, int line, const std::string &field,
                                 const std::string &message)
        : std::runtime_error(format(file, line, field, message)), file_(file), line_(line), field_(field)
    {
    }
}  // namespace ompl_formation
