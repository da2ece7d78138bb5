#include "YamlReader.h"

#include <cmath>
#include <sstream>

namespace ompl_formation
{
    YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
        : node_(std::move(node)), file_(std::move(file)), path_(std::move(path))
    {
        if (!node_.IsMap())
            throw ScenarioError(file_, line(), path_, "expected a map of fields");
    }

    std::string YamlReader::field(const std::string &key) const
    {
        return path_.empty() ? key : path_ + "." + key;
    }

    void YamlReader::fail(const std::string &key, const std::string &message) const
    {
        const YAML::Node n = node_[key];
        const int at = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : line();
        throw ScenarioError(file_, at, field(key), message);
    }

    bool YamlReader::has(const std::string &key) const
    {
        return node_[key].IsDefined() && !node_[key].IsNull();
    }

    YAML::Node YamlReader::get(const std::string &key) const
    {
        if (!has(key))
            throw ScenarioError(file_, line(), field(key), "missing required field");
        return node_[key];
    }

    void YamlReader::allowOnly(const std::set<std::string> &allowed) const
    {
        for (const auto &entry : node_)
        {
            const std::string key = entry.first.as<std::string>();
            if (allowed.count(key) == 0)
            {
                std::string names;
                for (const auto &a : allowed)
                    names += (names.empty() ? "" : ", ") + a;
                throw ScenarioError(file_, entry.first.Mark().line + 1, field(key),
                                    "unknown field; expected one of: " + names);
            }
        }
    }

    YamlReader YamlReader::child(const std::string &key) const
    {
        const YAML::Node n = get(key);
        if (!n.IsMap())
            fail(key, "expected a map of fields");
        return YamlReader(n, file_, field(key));
    }

    std::vector<YamlReader> YamlReader::list(const std::string &key, bool nonEmpty) const
    {
        const YAML::Node n = get(key);
        if (!n.IsSequence() || (nonEmpty && n.size() == 0))
            fail(key, nonEmpty ? "expected a non-empty list" : "expected a list");
        std::vector<YamlReader> items;
        for (std::size_t i = 0; i < n.size(); ++i)
            items.emplace_back(n[i], file_, field(key) + "[" + std::to_string(i) + "]");
        return items;
    }

    std::string YamlReader::text(const std::string &key) const
    {
        const YAML::Node n = get(key);
        if (!n.IsScalar())
            fail(key, "expected a string");
        return n.as<std::string>();
    }

    double YamlReader::number(const std::string &key, double lo, double hi, const std::string &expected) const
    {
        const YAML::Node n = get(key);
        double value = 0.0;
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || !std::isfinite(value))
            fail(key, "expected a number");
        if (value < lo || value > hi)
        {
            std::ostringstream s;
            s << "got " << value << ", expected " << expected;
            fail(key, s.str());
        }
        return value;
    }

    unsigned long YamlReader::count(const std::string &key) const
    {
        const YAML::Node n = get(key);
        unsigned long value = 0;
        if (!n.IsScalar() || !YAML::convert<unsigned long>::decode(n, value))
            fail(key, "expected a non-negative integer");
        return value;
    }

    Eigen::VectorXd YamlReader::vector(const std::string &key, int n) const
    {
        const YAML::Node v = get(key);
        if (!v.IsSequence() || static_cast<int>(v.size()) != n)
            fail(key, "expected a list of " + std::to_string(n) + " numbers");
        Eigen::VectorXd out(n);
        for (int i = 0; i < n; ++i)
            if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], out[i]) || !std::isfinite(out[i]))
                fail(key, "expected a list of " + std::to_string(n) + " numbers");
        return out;
    }

    Eigen::Vector3d YamlReader::direction(const std::string &key) const
    {
        const Eigen::Vector3d v = vector(key, 3);
        if (!(v.norm() > 1e-12))
            fail(key, "expected a non-zero vector");
        return v.normalized();
    }
}  // namespace ompl_formation
