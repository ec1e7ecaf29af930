// SPDX-License-Identifier: BSD-3-Clause
// Checking and drawing plans in Python: validate() (the independent checker of 'twinmcs validate') and render().
#include "Bindings.h"

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/render/Renderer.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/util/Exception.h>

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace twinmcs
{
    namespace
    {
        /** What validate() returns: the violations PlanValidator found (none: the plan is valid). */
        struct Validation
        {
            std::vector<Violation> violations;
            bool valid() const { return violations.empty(); }
        };
    }  // namespace

    void bindChecking(py::module_ &m)
    {
        py::class_<Violation>(m, "Violation", "One way a plan breaks its scenario's rules.")
            .def_readonly("time", &Violation::time, "when, s (0 for the plan as a whole)")
            .def_readonly("pair", &Violation::pair, "the pair concerned (empty for the plan as a whole)")
            .def_readonly("what", &Violation::what, "the text 'twinmcs validate' prints")
            .def("__repr__", [](const Violation &v) { return "<twinmcs.Violation " + v.what + ">"; });

        py::class_<Validation>(m, "Validation", "The result of validate().")
            .def_property_readonly("valid", &Validation::valid, "True if no violation was found")
            .def_readonly("violations", &Validation::violations, "the Violation values found, in time order")
            .def("__bool__", &Validation::valid)
            .def("__repr__", [](const Validation &v) {
                return v.valid() ? std::string("<twinmcs.Validation valid>")
                                 : "<twinmcs.Validation " + std::to_string(v.violations.size()) + " violation(s)>";
            });

        m.def("validate", [](const Scenario &scenario, const Plan &plan) {
            const py::gil_scoped_release released;
            return Validation{PlanValidator(scenario).validate(plan)};
        }, py::arg("scenario"), py::arg("plan"),
              "Checks the plan against the scenario at every instant with the independent checker of 'twinmcs\n"
              "validate' (format, names, speed, separation, goal, collisions with obstacles and between pairs).\n"
              "Releases the GIL.");

        m.def("render", [](const Scenario &scenario, const std::optional<Plan> &plan, const std::string &path,
                           double scale, std::optional<double> time) {
            RenderOptions options;
            options.scale = scale;
            options.time = time.value_or(-1.0);
            try
            {
                renderScenario(scenario, plan ? &*plan : nullptr, path, options);
            }
            catch (const ModelError &e)
            {
                throw py::value_error(e.what());
            }
            catch (const ompl::Exception &e)
            {
                throw py::value_error(e.what());
            }
        }, py::arg("scenario"), py::arg("plan").none(true), py::arg("path"), py::arg("scale") = 2.0,
              py::arg("time") = py::none(),
              "Draws the scenario, and the plan unless it is None, to a PNG or SVG file (by the ending of path), as 'twinmcs\n"
              "render' does. time (s): draw everything where it is then instead of the whole path.");
    }
}  // namespace twinmcs
