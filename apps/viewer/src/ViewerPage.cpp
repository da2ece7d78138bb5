#include "viewer/ViewerPage.h"

#include "ompl_formation/smoothing/PathWriter.h"
#include "viewer/JsonValue.h"

#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ompl_formation::apps
{
    namespace
    {
        std::string readText(const fs::path &file)
        {
            std::ifstream in(file, std::ios::binary | std::ios::ate);
            if (!in)
                throw std::runtime_error("cannot read " + file.string());
            // Read at its size in one go: a stream buffer would copy a 200 MB trajectory.json twice.
            const std::streamoff size = in.tellg();
            if (size < 0)
                throw std::runtime_error("cannot read " + file.string() + ": not a regular file");
            std::string text(static_cast<std::size_t>(size), '\0');
            in.seekg(0);
            if (!in.read(text.data(), static_cast<std::streamsize>(text.size())))
                throw std::runtime_error("cannot read " + file.string());
            return text;
        }

        /** Appends \a json to \a out with every '<' written as \u003c, so that no "</script>" or "<!--" can
           end or confuse the script element holding it ('<' only occurs inside JSON strings, where the escape
            is the same character). */
        void appendScriptSafe(std::string &out, std::string_view json)
        {
            out.reserve(out.size() + json.size());
            for (const char c : json)
                if (c == '<')
                    out += "\\u003c";
                else
                    out += c;
        }

        /** Drops from trajectory.json what the page does not draw and can recompute (docs/viewer.md): the
            spacecraft's rates, inputs and inertia, the pointing constraints' per-point vectors, and the
            collision margins where the file has the radius and safety fraction to recompute them from the
            positions (||r_i - r_j|| - R, - R (1 + s)); with 64 spacecraft these are most of the file. */
        void slim(JsonValue &trajectory)
        {
            if (JsonValue *craft = trajectory.find("spacecraft"))
                for (JsonValue &c : craft->elements())
                    for (const char *key : {"rate", "force", "torque", "inertia"})
                        c.erase(key);
            const bool recompute = trajectory.find("collision_radius") && trajectory.find("safety_margin");
            if (JsonValue *constraints = trajectory.find("constraints"))
                for (JsonValue &c : constraints->elements())
                {
                    for (const char *key : {"cosine", "vector", "axis"})
                        c.erase(key);
                    const JsonValue *kind = c.find("kind");
                    if (recompute && kind && kind->string() == "collision")
                    {
                        c.erase("true_margin");
                        c.erase("safe_margin");
                    }
                }
        }

        /** The text of a JavaScript library to inline; refuses one that would end its script element. */
        std::string library(const fs::path &file)
        {
            if (!fs::exists(file))
                throw std::runtime_error(file.string() + " not found (Debian: apt-get install libjs-three)");
            std::string text = readText(file);
            std::string lower = text;
            for (char &c : lower)
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos)
                throw std::runtime_error(file.string() + " contains '</script' or '<!--': cannot be inlined");
            return text;
        }

        /** Replaces the one occurrence of \a marker in \a page by \a text. */
        void substitute(std::string &page, const std::string &marker, const std::string &text,
                        const fs::path &templateFile)
        {
            const auto at = page.find(marker);
            if (at == std::string::npos || page.find(marker, at + 1) != std::string::npos)
                throw std::runtime_error(templateFile.string() + ": expected the marker " + marker + " once");
            page.replace(at, marker.size(), text);
        }

        /** The directory of the running program, or "" if unknown. */
        fs::path programDirectory()
        {
            std::error_code error;
            const fs::path exe = fs::read_symlink("/proc/self/exe", error);
            return error ? fs::path() : exe.parent_path();
        }

        /** The geometry of \a file's problem as PathWriter writes it, as a JSON object, or "" with a note
            in \a notes if the file cannot be read or is not the problem of the result \a scenarioName. */
        std::string scene(const std::string &file, const std::string &scenarioName,
                          std::vector<std::string> &notes)
        {
            if (file.empty())
                return "";
            if (!fs::exists(file))
            {
                notes.push_back("scenario file " + file + " not found: geometry only from the result files");
                return "";
            }
            try
            {
                const ProblemFile problem = ProblemFile::load(file);
                const std::string name =
                    problem.formation() ? problem.formation()->name : problem.plane()->name;
                if (!scenarioName.empty() && name != scenarioName)
                {
                    notes.push_back("scenario file " + file + " is '" + name + "', the result '" +
                                    scenarioName + "': its geometry is not used");
                    return "";
                }
                std::ostringstream text;
                JsonWriter json(text);
                json.beginObject().field("file", file);
                if (problem.formation())
                    PathWriter::writeGeometry(json, *problem.formation());
                else
                    PathWriter::writeGeometry(json, *problem.plane());
                json.endObject();
                return text.str();
            }
            catch (const std::exception &e)
            {
                notes.push_back(std::string("scenario file not used: ") + e.what());
                return "";
            }
        }
    }  // namespace

    ViewerPage::ViewerPage()
    {
        if (const char *dir = std::getenv("FORMATION_VIEWER_DIR"); dir != nullptr && *dir != '\0')
            templateDir_ = dir;
        else if (const fs::path installed = programDirectory() / ".." / FORMATION_VIEWER_INSTALL_SUBDIR;
                 fs::exists(installed / "view.html"))
            templateDir_ = installed.lexically_normal().string();
        else
            templateDir_ = FORMATION_VIEWER_SOURCE_DIR;
        const char *three = std::getenv("FORMATION_THREE_DIR");
        threeDir_ = three != nullptr && *three != '\0' ? three : FORMATION_THREE_DIR;
    }

    std::vector<std::string> ViewerPage::write(const std::string &resultDir, const std::string &output) const
    {
        const fs::path dir(resultDir);
        std::vector<std::string> notes;
        std::string data = "{\"format\": \"ompl_formation view 1\"";
        std::string scenarioFile = scenarioFile_, scenarioName;
        bool haveMotion = false;
        for (const char *name : {"summary", "trajectory", "path"})
        {
            const fs::path file = dir / (std::string(name) + ".json");
            data += ",\n\"" + std::string(name) + "\": ";
            if (!fs::exists(file))
            {
                data += "null";
                continue;
            }
            const std::string text = readText(file);
            JsonValue json = JsonValue::parse(text, file.string());
            if (json.type() != JsonValue::Type::Object)
                throw std::runtime_error(file.string() + ": expected a JSON object");
            if (std::string(name) == "summary")
            {
                if (const JsonValue *f = json.find("scenario_file"); f && scenarioFile.empty())
                    scenarioFile = f->string();
                if (const JsonValue *n = json.find("scenario"))
                    scenarioName = n->string();
            }
            else
                haveMotion = true;
            if (std::string(name) == "trajectory")
                slim(json);
            std::string compact;
            json.write(compact);
            appendScriptSafe(data, compact);
        }
        if (!haveMotion)
            throw std::runtime_error("no trajectory.json or path.json in " + resultDir);
        if (!fs::exists(dir / "summary.json"))
            notes.push_back("no summary.json in " + resultDir);
        const std::string geometry = scene(scenarioFile, scenarioName, notes);
        data += ",\n\"scene\": ";
        if (geometry.empty())
            data += "null";
        else
            appendScriptSafe(data, geometry);
        std::ostringstream noteList;
        {
            JsonWriter json(noteList);
            json.beginArray();
            for (const std::string &n : notes)
                json.value(n);
            json.endArray();
        }
        data += ",\n\"notes\": ";
        appendScriptSafe(data, noteList.str());
        data += "}";

        const fs::path templates(templateDir_), three(threeDir_);
        const fs::path pageFile = templates / "view.html";
        if (!fs::exists(pageFile))
            throw std::runtime_error("viewer template " + pageFile.string() +
                                     " not found (set FORMATION_VIEWER_DIR)");
        std::string page = readText(pageFile);
        substitute(page, "/*@VIEWER_CSS@*/", readText(templates / "viewer.css"), pageFile);
        substitute(page, "/*@THREE_JS@*/", library(three / "three.min.js"), pageFile);
        substitute(page, "/*@ORBIT_CONTROLS_JS@*/", library(three / "examples/js/controls/OrbitControls.js"),
                   pageFile);
        substitute(page, "/*@VIEWER_JS@*/", library(templates / "viewer.js"), pageFile);
        substitute(page, "/*@VIEW_DATA@*/", data, pageFile);

        AtomicFile file(output.empty() ? (dir / "view.html").string() : output);
        file.stream() << page;
        file.commit();
        return notes;
    }

    bool ViewerPage::writeAndReport(const std::string &resultDir, const std::string &output,
                                    const std::string &program, const ProgressLog &log) const
    {
        const std::string file = output.empty() ? resultDir + "/view.html" : output;
        try
        {
            for (const std::string &note : write(resultDir, output))
                log("viewer: " + note);
        }
        catch (const std::exception &e)
        {
            std::cerr << program << ": " << file << " not written: " << e.what() << "\n";
            return false;
        }
        log("wrote " + file + " (the 3D viewer: open it in a browser)");
        return true;
    }
}  // namespace ompl_formation::apps
