// formation-view: writes view.html, the self-contained 3D viewer (docs/viewer.md), from an existing
// result directory of formation-plan, also one written before formation-plan wrote the viewer itself.
// Exit codes: 0 written, 2 bad input or the page could not be written.
#include "support/CommandLine.h"
#include "support/ProgressLog.h"
#include "viewer/ViewerPage.h"

#include <boost/program_options.hpp>

namespace po = boost::program_options;
using namespace ompl_formation;

namespace
{
    /** The program (exit codes above); errors that leave it are mapped by CommandLine::run(). */
    int run(int argc, char **argv)
    {
        std::string dir, out, scenario, templates, three;
        apps::ViewerPage page;
        const std::string templateHelp =
            "directory of view.html, viewer.css, viewer.js (default: " + page.getTemplateDirectory() + ")";
        const std::string threeHelp =
            "directory of three.min.js, Debian libjs-three (default: " + page.getThreeDirectory() + ")";
        po::options_description visible("Options");
        auto add = visible.add_options();
        add("help,h", "print this help and exit");
        add("out,o", po::value(&out), "the page to write (default: DIR/view.html)");
        add("scenario", po::value(&scenario),
            "scenario file for the geometry of results that lack it (default: the one summary.json names)");
        add("template-dir", po::value(&templates), templateHelp.c_str());
        add("three-dir", po::value(&three), threeHelp.c_str());
        po::variables_map vm;
        const apps::CommandLine line("formation-view",
                                     "Usage: formation-view DIR [options]\n"
                                     "Writes DIR/view.html from formation-plan's result files in DIR.\n",
                                     "DIR", dir);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        if (!templates.empty())
            page.setTemplateDirectory(templates);
        if (!three.empty())
            page.setThreeDirectory(three);
        page.setScenarioFile(scenario);
        return page.writeAndReport(dir, out, "formation-view", apps::ProgressLog(false)) ? 0 : 2;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("formation-view", [&] { return run(argc, argv); });
}
