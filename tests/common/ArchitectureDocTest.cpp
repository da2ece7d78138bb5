// docs/architecture.md's module table against the build: the project modules each row's "depends on"
// column names are exactly those its CMake target links directly (module_dependencies.txt, written
// at configure time by formation_write_module_graph), and every module has a row.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace
{
    using Graph = std::map<std::string, std::set<std::string>>;

    Graph builtGraph()
    {
        std::ifstream in(std::string(FORMATION_BINARY_DIR) + "/module_dependencies.txt");
        REQUIRE(in.good());
        Graph graph;
        std::string line;
        while (std::getline(in, line))
        {
            const auto colon = line.find(':');
            REQUIRE(colon != std::string::npos);
            std::istringstream deps(line.substr(colon + 1));
            std::set<std::string> &out = graph[line.substr(0, colon)];
            for (std::string d; deps >> d;)
                out.insert(d);
        }
        return graph;
    }

    /** Per "| `MODULE/` | ... | DEPENDS |" row of the page whose MODULE is in \a modules, the modules
        among \a modules that its last column names as words. */
    Graph documentedGraph(const std::set<std::string> &modules)
    {
        std::ifstream in(std::string(FORMATION_SOURCE_DIR) + "/docs/architecture.md");
        REQUIRE(in.good());
        const std::regex row(R"(^\| `([a-z_]+)/` \|.*\|([^|]*)\|\s*$)");
        Graph graph;
        std::string line;
        while (std::getline(in, line))
        {
            std::smatch m;
            if (!std::regex_match(line, m, row) || modules.count(m[1]) == 0)
                continue;
            const std::string depends = m[2];
            std::set<std::string> &out = graph[m[1]];
            for (const std::string &module : modules)
                if (std::regex_search(depends, std::regex("(^|[^a-z_])" + module + "([^a-z_]|$)")))
                    out.insert(module);
        }
        return graph;
    }
}  // namespace

TEST_CASE("docs/architecture.md names exactly the module dependencies the CMake targets declare", "[docs]")
{
    const Graph built = builtGraph();
    std::set<std::string> modules;
    for (const auto &entry : built)
        modules.insert(entry.first);
    REQUIRE(modules.size() >= 5);
    const Graph documented = documentedGraph(modules);
    for (const std::string &module : modules)
    {
        INFO("module " << module);
        REQUIRE(documented.count(module) == 1);
        CHECK(documented.at(module) == built.at(module));
    }
}
