#ifndef OMPL_FORMATION_APPS_VIEWER_VIEWER_PAGE_
#define OMPL_FORMATION_APPS_VIEWER_VIEWER_PAGE_

#include "support/ProgressLog.h"

#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief Writes view.html, the self-contained 3D viewer of one result directory (docs/viewer.md):
        the page template (apps/viewer/template: view.html, viewer.css, viewer.js), three.js and its
        OrbitControls from Debian's libjs-three, and the directory's summary.json, trajectory.json and
        path.json, all inlined into one file that needs no network. Results written before the files
        carried their geometry (workspace box, collision radius, safety fraction) get it from the
        scenario file that summary.json names, when that file can still be read. The file is written
        atomically (AtomicFile): a reader sees the previous view.html or the whole new one. */
    class ViewerPage
    {
      public:
        /** \brief A page with the default asset directories (templateDirectory(), threeDirectory()). */
        ViewerPage();

        /** \brief Directory of view.html, viewer.css and viewer.js; default: $FORMATION_VIEWER_DIR, else
            share/ompl_formation/viewer beside the installed program, else the source tree's
            apps/viewer/template. */
        void setTemplateDirectory(std::string dir) { templateDir_ = std::move(dir); }
        /** \brief See setTemplateDirectory(). */
        const std::string &getTemplateDirectory() const { return templateDir_; }

        /** \brief Directory holding three.min.js and examples/js/controls/OrbitControls.js; default:
            $FORMATION_THREE_DIR, else the one CMake found (/usr/share/javascript/three). */
        void setThreeDirectory(std::string dir) { threeDir_ = std::move(dir); }
        /** \brief See setThreeDirectory(). */
        const std::string &getThreeDirectory() const { return threeDir_; }

        /** \brief Scenario file for the geometry of old results; default "" = the one summary.json names. */
        void setScenarioFile(std::string file) { scenarioFile_ = std::move(file); }

        /** \brief Writes \a resultDir/view.html (or \a output if not empty) from the result files in
            \a resultDir, which must hold trajectory.json or path.json. Returns what the page could not
            get (e.g. "scenario file x.yaml not found: no workspace box"), also shown in the page.
            \throws std::runtime_error naming the file that is missing or cannot be written. */
        std::vector<std::string> write(const std::string &resultDir, const std::string &output = "") const;

        /** \brief write(), reported for program \a program: the notes and "wrote FILE" through \a log, a
            failure as "PROGRAM: view.html not written: why" on stderr even when \a log is quiet (a viewer
            that cannot be written does not fail the run that solved). Returns whether it was written. */
        bool writeAndReport(const std::string &resultDir, const std::string &output,
                            const std::string &program, const ProgressLog &log) const;

      private:
        std::string templateDir_, threeDir_, scenarioFile_;
    };
}  // namespace ompl_formation::apps

#endif
