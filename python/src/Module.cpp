// SPDX-License-Identifier: BSD-3-Clause
// The Python module twinmcs._twinmcs (imported by the package twinmcs): scenarios, planning, validation and
// rendering of robot pairs carrying a stick, over the library's public API.
#include "Bindings.h"

#include <twinmcs/model/Version.h>

#include <ompl/util/Console.h>

PYBIND11_MODULE(_twinmcs, m)
{
    m.doc() = "twinmcs: motion planning for robot pairs that carry a stick (Twin-MCS and OMPL's planners).";
    m.attr("__version__") = twinmcs::version();
    // As the command line: OMPL's informational messages are not shown unless asked for.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    m.def(
        "set_log_level",
        [](const std::string &level) {
            if (level == "debug")
                ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
            else if (level == "info")
                ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
            else if (level == "warn")
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            else if (level == "error")
                ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            else if (level == "none")
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            else
                throw pybind11::value_error("log level must be debug, info, warn, error or none, got '" + level + "'");
        },
        pybind11::arg("level"), "Sets which of OMPL's messages are printed: debug, info, warn (the default), error, none.");
    twinmcs::bindScenario(m);
    twinmcs::bindPlanning(m);
    twinmcs::bindChecking(m);
    twinmcs::bindSetup(m);
}
