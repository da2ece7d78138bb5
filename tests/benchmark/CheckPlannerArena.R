# Drives Planner Arena's server (OMPL 1.5, Debian's ompl-plannerarena) headless with
# shiny::testServer on a benchmark database: for every experiment, the inputs its page would hold
# (problem, version, a widget value for each problem parameter the experiment has, all planners), and
# the overall-performance plot is built. Usage: Rscript CheckPlannerArena.R APPDIR DATABASE [BROKEN]:
# every experiment of DATABASE must plot; of BROKEN (if given), one at least must not.
# Planner Arena loads the R packages pool (not in Debian 12) and shinyjs (whose V8 dependency
# is not installable next to a non-Debian nodejs): minimal stand-ins are made for the missing ones
# (pool's dbPool is a plain DBI connection; shinyjs is not used by the server but by the page).
args <- commandArgs(trailingOnly = TRUE)
app <- args[1]

lib <- file.path(tempdir(), "stand-ins")
dir.create(lib, showWarnings = FALSE)
stand_in <- function(name, code, exports) {
    if (requireNamespace(name, quietly = TRUE))
        return(invisible())
    src <- file.path(tempdir(), name)
    dir.create(file.path(src, "R"), recursive = TRUE, showWarnings = FALSE)
    writeLines(c(paste("Package:", name), "Version: 0.0.0", "Title: Stand-in for the tests",
                 "Description: Stand-in.", "License: BSD_3_clause", "Imports: DBI"),
               file.path(src, "DESCRIPTION"))
    writeLines(paste0("export(", exports, ")"), file.path(src, "NAMESPACE"))
    writeLines(code, file.path(src, "R", "standin.R"))
    install.packages(src, lib = lib, repos = NULL, type = "source", quiet = TRUE)
}
stand_in("pool", c("dbPool <- function(drv, ...) DBI::dbConnect(drv, ...)",
                   "poolClose <- function(pool) DBI::dbDisconnect(pool)"), c("dbPool", "poolClose"))
stand_in("shinyjs", c("useShinyjs <- function(...) NULL", "extendShinyjs <- function(...) NULL",
                      "js <- list(refresh = function() NULL)"), c("useShinyjs", "extendShinyjs", "js"))
.libPaths(c(lib, .libPaths()))

suppressPackageStartupMessages(library(shiny))
setwd(app)
source("global.R")
server <- source("server.R")$value

# The number of experiments of \a database whose overall-performance plot fails (each one printed).
failures_of <- function(database) {
    db <- DBI::dbConnect(RSQLite::SQLite(), database)
    experiments <- DBI::dbGetQuery(db, "SELECT * FROM experiments")
    planners <- DBI::dbGetQuery(db, "SELECT DISTINCT e.name AS experiment, p.name AS planner FROM runs r
        JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id")
    DBI::dbDisconnect(db)
    params <- if (ncol(experiments) > 12) names(experiments)[13:ncol(experiments)] else character(0)
    failures <- 0
    for (k in seq_len(nrow(experiments))) {
        problem <- experiments$name[k]
        inputs <- list(database = list(datapath = database), perf_problem = problem,
                       perf_version = experiments$version[k], perf_attr = "time",
                       perf_planners = planners$planner[planners$experiment == problem],
                       perf_show_simplified = FALSE, perf_hide_outliers = FALSE,
                       perf_show_as_cdf = FALSE, perf_show_param_box_plots = FALSE, perf_y_log_scale = FALSE,
                       font_family = "Helvetica", font_size = 12)
        # The page shows a widget only for a parameter this experiment has a value of.
        for (p in params)
            if (!is.na(experiments[[p]][k]))
                inputs[[paste0("perfproblem_param", p)]] <- as.character(experiments[[p]][k])
        outcome <- tryCatch({
            testServer(server, {
                do.call(session$setInputs, inputs)
                plot <- perf_plot()
                grDevices::pdf(NULL)
                print(plot)
                grDevices::dev.off()
            })
            "plotted"
        }, error = function(e) conditionMessage(e))
        cat(sprintf("%s: %s: overall performance of %d planners: %s\n", basename(database), problem,
                    length(inputs$perf_planners), outcome))
        if (outcome != "plotted")
            failures <- failures + 1
    }
    c(failures = failures, experiments = nrow(experiments))
}

good <- failures_of(normalizePath(args[2]))
ok <- good[["failures"]] == 0 && good[["experiments"]] >= 2
if (length(args) > 2)
    ok <- ok && failures_of(normalizePath(args[3]))[["failures"]] > 0
quit(status = if (ok) 0 else 1)
