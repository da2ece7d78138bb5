// ViewerPage: view.html holds the template, three.js and the result files the page draws (slimmed),
// escaped so that no data can end its script element; results lacking their geometry get it from the
// scenario file; failures name what is missing and leave the previous page in place.
#include "viewer/JsonValue.h"
#include "viewer/ViewerPage.h"

#include "../common/TestFiles.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace ompl_formation::apps;
using ompl_formation::test::occurrences;
using ompl_formation::test::readText;

namespace
{
    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    void writeText(const fs::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
    }

    /** A two-spacecraft result as formation-plan writes it (abridged), with a hostile spacecraft name. */
    fs::path result(const std::string &name, const std::string &scenarioFile, bool geometry)
    {
        const fs::path dir = freshDir(name);
        writeText(dir / "summary.json", "{\"scenario\": \"crossing_8\", \"scenario_file\": \"" +
                                            scenarioFile +
                                            "\", \"kind\": \"formation\", \"dynamics\": \"zoh\"}");
        const std::string craft =
            "\"position\": [[0, 0, 0], [1, 0, 0]], \"velocity\": [[0, 0, 0], [0, 0, 0]], "
            "\"attitude\": [[0, 0, 0, 1], [0, 0, 0, 1]], \"rate\": [[0, 0, 0], [0, 0, 0]], "
            "\"force\": [[1, 0, 0], [0, 0, 0]], \"torque\": [[0, 0, 0], [0, 0, 0]], "
            "\"inertia\": [1, 0, 0, 0, 1, 0, 0, 0, 1]";
        writeText(
            dir / "trajectory.json",
            std::string("{\"format\": \"ompl_formation trajectory 1\", \"scenario\": \"crossing_8\", ") +
                "\"time_step\": 1, \"num_steps\": 1, \"duration\": 1, \"time\": [0, 1], " +
                (geometry ? "\"workspace\": {\"lower\": [-1, -1, -1], \"upper\": [2, 1, 1]}, "
                            "\"collision_radius\": 0.5, \"safety_margin\": 0.02, "
                          : "") +
                "\"spacecraft\": [{\"name\": \"a</script><!--\", " + craft + "}, {\"name\": \"b\", " + craft +
                "}], \"pointing\": [], \"constraints\": [{\"name\": \"collision a-b\", \"kind\": "
                "\"collision\", "
                "\"spacecraft\": [\"a</script><!--\", \"b\"], \"true_margin\": [1.5, 0.5], "
                "\"safe_margin\": [1.49, 0.49]}]}");
        return dir;
    }

    /** The data the page embeds, parsed. */
    struct Embedded
    {
        std::string text;
        JsonValue data;
    };

    Embedded embedded(const fs::path &page)
    {
        Embedded e{readText(page), {}};
        const std::string open = "<script id=\"view-data\" type=\"application/json\">";
        const auto from = e.text.find(open);
        REQUIRE(from != std::string::npos);
        const auto begin = from + open.size(), end = e.text.find("</script>", begin);
        REQUIRE(end != std::string::npos);
        e.text = e.text.substr(begin, end - begin);
        e.data = JsonValue::parse(e.text, page.string());
        return e;
    }

    const std::string crossing8 = std::string(FORMATION_SOURCE_DIR) + "/scenarios/crossing_8.yaml";
}  // namespace

TEST_CASE("ViewerPage inlines the template, three.js and the slimmed result files", "[ViewerPage]")
{
    const fs::path dir = result("viewer_page", crossing8, true);
    const ViewerPage page;
    CHECK(page.write(dir.string()).empty());
    CHECK(fs::exists(dir / "view.html"));
    CHECK_FALSE(fs::exists(dir / "view.html.partial"));
    const std::string html = readText(dir / "view.html");
    // Four script elements and no more: the data's "</script>" and "<!--" are escaped.
    CHECK(occurrences(html, "</script>") == 4);
    CHECK(occurrences(html, "<!--") == 1);  // the template's own comment
    CHECK(occurrences(html, "@*/") == 0);   // every marker filled
    CHECK(html.find("REVISION=\"111\"") != std::string::npos);
    CHECK(html.find("OrbitControls") != std::string::npos);
    Embedded e = embedded(dir / "view.html");
    CHECK(e.text.find("a\\u003c/script>\\u003c!--") != std::string::npos);
    JsonValue *trajectory = e.data.find("trajectory");
    REQUIRE(trajectory != nullptr);
    JsonValue &craft = trajectory->find("spacecraft")->elements()[0];
    CHECK(craft.find("position") != nullptr);
    CHECK(craft.find("velocity") != nullptr);
    for (const char *dropped : {"rate", "force", "torque", "inertia"})
        CHECK(craft.find(dropped) == nullptr);
    // The collision margins are recomputed by the page from the positions and the radius.
    JsonValue &collision = trajectory->find("constraints")->elements()[0];
    CHECK(collision.find("name") != nullptr);
    CHECK(collision.find("true_margin") == nullptr);
    CHECK(e.data.find("summary")->find("dynamics")->string() == "zoh");
    CHECK(e.data.find("path")->type() == JsonValue::Type::Null);
    // crossing_8's own geometry, from its scenario file.
    std::string scene;
    e.data.find("scene")->find("workspace")->write(scene);
    CHECK(scene == "{\"lower\":[-15,-15,-15],\"upper\":[15,15,15]}");
}

TEST_CASE("ViewerPage keeps the collision margins of a result that lacks the radius", "[ViewerPage]")
{
    const fs::path dir = result("viewer_page_old", "/nonexistent/crossing_8.yaml", false);
    const std::vector<std::string> notes = ViewerPage().write(dir.string());
    REQUIRE(notes.size() == 1);
    CHECK(notes[0] ==
          "scenario file /nonexistent/crossing_8.yaml not found: geometry only from the result files");
    Embedded e = embedded(dir / "view.html");
    CHECK(e.data.find("scene")->type() == JsonValue::Type::Null);
    std::string margins;
    e.data.find("trajectory")->find("constraints")->elements()[0].find("true_margin")->write(margins);
    CHECK(margins == "[1.5,0.5]");
    std::string written;
    e.data.find("notes")->write(written);
    CHECK(written ==
          "[\"scenario file /nonexistent/crossing_8.yaml not found: geometry only from the result files\"]");
}

TEST_CASE("ViewerPage ignores a scenario file of another problem", "[ViewerPage]")
{
    const fs::path dir =
        result("viewer_page_other", std::string(FORMATION_SOURCE_DIR) + "/scenarios/crossing_16.yaml", false);
    const std::vector<std::string> notes = ViewerPage().write(dir.string());
    REQUIRE(notes.size() == 1);
    CHECK(notes[0].find("is 'crossing_16', the result 'crossing_8': its geometry is not used") !=
          std::string::npos);
}

TEST_CASE("ViewerPage failures name what is missing and keep the previous page", "[ViewerPage]")
{
    const fs::path empty = freshDir("viewer_page_empty");
    CHECK_THROWS_WITH(ViewerPage().write(empty.string()),
                      "no trajectory.json or path.json in " + empty.string());

    const fs::path dir = result("viewer_page_fail", crossing8, true);
    writeText(dir / "view.html", "previous");
    ViewerPage page;
    page.setTemplateDirectory((dir / "no_template").string());
    CHECK_THROWS_WITH(page.write(dir.string()), Catch::Contains("no_template/view.html not found"));
    page = ViewerPage();
    page.setThreeDirectory((dir / "no_three").string());
    CHECK_THROWS_WITH(page.write(dir.string()), Catch::Contains("no_three/three.min.js not found"));
    CHECK(readText(dir / "view.html") == "previous");
    CHECK_FALSE(fs::exists(dir / "view.html.partial"));
    // writeAndReport() reports instead of throwing: a solved run stays solved.
    CHECK_FALSE(page.writeAndReport(dir.string(), "", "test", ProgressLog(true)));

    writeText(dir / "trajectory.json", "{\"time\": [0, 1");
    CHECK_THROWS_WITH(ViewerPage().write(dir.string()),
                      (dir / "trajectory.json").string() + ": invalid JSON at byte 14: unexpected end");
    CHECK(readText(dir / "view.html") == "previous");
}
