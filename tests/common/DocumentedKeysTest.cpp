// Every key a problem-file loader accepts is documented: each key of each allowOnly({...}) list in the
// loader's source must appear as a whole word inside a backquoted span of its schema page (`key`,
// `{key: ...}`, `{a, key, b}`).
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    std::string read(const std::string &relative)
    {
        std::ifstream in(std::string(FORMATION_SOURCE_DIR) + "/" + relative);
        REQUIRE(in.good());
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** The string literals inside every allowOnly( ... ) call of \a source. */
    std::set<std::string> acceptedKeys(const std::string &source)
    {
        std::set<std::string> keys;
        const std::regex call(R"(allowOnly\(\s*\{([^}]*)\})");
        const std::regex literal(R"re("([^"]+)")re");
        for (auto c = std::sregex_iterator(source.begin(), source.end(), call); c != std::sregex_iterator();
             ++c)
        {
            const std::string list = (*c)[1];
            for (auto l = std::sregex_iterator(list.begin(), list.end(), literal);
                 l != std::sregex_iterator(); ++l)
                keys.insert((*l)[1]);
        }
        return keys;
    }

    void checkDocumented(const std::string &loader, const std::string &page)
    {
        const std::set<std::string> keys = acceptedKeys(read(loader));
        REQUIRE(keys.size() >= 10);  // the pattern still finds the lists
        const std::string doc = read(page);
        std::vector<std::string> spans;
        const std::regex quoted("`([^`]*)`");
        for (auto q = std::sregex_iterator(doc.begin(), doc.end(), quoted); q != std::sregex_iterator(); ++q)
            spans.push_back((*q)[1]);
        for (const std::string &key : keys)
        {
            const std::regex word("(^|[^A-Za-z0-9_])" + key + "([^A-Za-z0-9_]|$)");
            const bool documented =
                std::any_of(spans.begin(), spans.end(),
                            [&](const std::string &span) { return std::regex_search(span, word); });
            INFO(loader << " accepts '" << key << "', which " << page << " does not document");
            CHECK(documented);
        }
    }
}  // namespace

TEST_CASE("Every key the formation and plane scenario loader accepts is in docs/scenarios.md", "[docs]")
{
    checkDocumented("spaces/src/ScenarioLoader.cpp", "docs/scenarios.md");
}

TEST_CASE("Every key the optimal-control loader accepts is in docs/ocp.md", "[docs]")
{
    checkDocumented("ocp/src/OcpScenarioLoader.cpp", "docs/ocp.md");
}
