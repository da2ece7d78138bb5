#include "YamlReader.h"

#include "Utf8.h"
#include "ompl_formation/common/InputFile.h"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace ompl_formation
{
    namespace
    {
        /** Steps over a document's parser events, keeping where the last document started. */
        class DocumentStart : public YAML::EventHandler
        {
          public:
            YAML::Mark mark;

            void OnDocumentStart(const YAML::Mark &at) override { mark = at; }
            void OnDocumentEnd() override {}
            void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
            void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
            void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t,
                          const std::string &) override
            {
            }
            void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                                 YAML::EmitterStyle::value) override
            {
            }
            void OnSequenceEnd() override {}
            void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                            YAML::EmitterStyle::value) override
            {
            }
            void OnMapEnd() override {}
        };

        /** Fails on a non-scalar or repeated key anywhere below \a root; visits at most \a budget nodes
            (an alias is visited again each time it is used, so the budget bounds alias expansion). */
        void checkKeys(const YAML::Node &root, const std::string &origin, std::size_t budget)
        {
            std::vector<YAML::Node> pending{root};
            std::size_t visited = 0;
            while (!pending.empty())
            {
                const YAML::Node node = pending.back();
                pending.pop_back();
                if (++visited > budget)
                    throw ScenarioError(origin, node.Mark().line + 1, "",
                                        "YAML aliases expand to more nodes than the file has characters");
                if (node.IsSequence())
                    for (const auto &element : node)
                        pending.push_back(element);
                if (!node.IsMap())
                    continue;
                std::map<std::string, int> lines;
                for (const auto &entry : node)
                {
                    const int line = entry.first.Mark().line + 1;
                    if (!entry.first.IsScalar())
                        throw ScenarioError(origin, line, "",
                                            "expected a plain text key, got a list or a map");
                    const std::string key = entry.first.Scalar();
                    const auto [it, inserted] = lines.emplace(key, line);
                    if (!inserted)
                        throw ScenarioError(
                            origin, line, key,
                            "duplicate key (first given on line " + std::to_string(it->second) + ")");
                    pending.push_back(entry.second);
                }
            }
        }
    }  // namespace

    YAML::Node YamlReader::parse(const std::string &text, const std::string &origin)
    {
        YAML::Node document;
        std::optional<YAML::Mark> second;
        try
        {
            document = YAML::Load(text);
            // At most two documents are stepped over, not all loaded: on some malformed input (",\x01\x02")
            // yaml-cpp 0.7's parser yields empty documents without end, and YAML::LoadAll grows until
            // memory runs out.
            std::istringstream in(text);
            YAML::Parser parser(in);
            DocumentStart start;
            if (parser.HandleNextDocument(start) && parser.HandleNextDocument(start))
                second = start.mark;
        }
        catch (const YAML::ParserException &e)
        {
            throw ScenarioError(origin, e.mark.line + 1, "", "malformed YAML: " + e.msg);
        }
        if (second)
            throw ScenarioError(origin, second->line + 1, "",
                                "expected one YAML document, got more (a second one starts here)");
        if (!document)
            return YAML::Node();
        checkKeys(document, origin, text.size() + 16);
        return document;
    }

    YAML::Node YamlReader::load(const std::string &path)
    {
        return parse(InputFile::read(path), path);
    }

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
            if (!entry.first.IsScalar())  // parse() refuses these; a node built otherwise may hold them
                throw ScenarioError(file_, entry.first.Mark().line + 1, path_,
                                    "expected a plain text key, got a list or a map");
            const std::string key = entry.first.Scalar();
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
        const std::string value = n.Scalar();
        if (!Utf8::valid(value))
            fail(key, "expected UTF-8 text");
        for (const char c : value)
            if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t')
                fail(key, "expected text without control characters");
        return value;
    }

    std::string YamlReader::name(const std::string &key) const
    {
        const std::string value = text(key);
        if (value.empty() || value.find_first_of(",\"\n\t") != std::string::npos)
            fail(key, "expected a non-empty name without commas, double quotes, tabs or newlines, got '" +
                          value + "'");
        return value;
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

    long long YamlReader::integer(const std::string &key, long long lo, long long hi,
                                  const std::string &expected) const
    {
        const YAML::Node n = get(key);
        long long value = 0;
        if (!n.IsScalar() || !YAML::convert<long long>::decode(n, value) || value < lo || value > hi)
            fail(key, "expected " + expected);
        return value;
    }

    double YamlReader::number(const std::string &key, double fallback, double lo, double hi,
                              const std::string &expected) const
    {
        return has(key) ? number(key, lo, hi, expected) : fallback;
    }

    long long YamlReader::integer(const std::string &key, long long fallback, long long lo, long long hi,
                                  const std::string &expected) const
    {
        return has(key) ? integer(key, lo, hi, expected) : fallback;
    }

    std::string YamlReader::text(const std::string &key, const std::string &fallback) const
    {
        return has(key) ? text(key) : fallback;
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
        // stableNorm: the plain norm of [1e308, 1e308, 0] overflows.
        if (!(v.stableNorm() > 1e-12))
            fail(key, "expected a non-zero vector");
        return v.stableNormalized();
    }
}  // namespace ompl_formation
