// SPDX-License-Identifier: BSD-3-Clause
// Planning in Python: Plan, PlanPair, plan() (the GIL released while planning), load_plan, planners and
// planner_params.
#include "Bindings.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/planners/PlannerParameters.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/util/Exception.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace twinmcs
{
    namespace
    {
        py::array_t<double> waypointArray(const std::vector<Waypoint> &waypoints)
        {
            py::array_t<double> out({static_cast<py::ssize_t>(waypoints.size()), static_cast<py::ssize_t>(5)});
            auto view = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < waypoints.size(); ++k)
                for (std::size_t c = 0; c < 5; ++c)
                    view(k, c) = waypoints[k][c];
            return out;
        }

        /** A parameter value as the planner's ParamSet reads it: bool as 0/1, numbers and text as Python spells them. */
        std::string paramText(const std::string &key, const py::handle &value)
        {
            if (py::isinstance<py::bool_>(value))
                return value.cast<bool>() ? "1" : "0";
            if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::isinstance<py::str>(value))
                return py::str(value).cast<std::string>();
            throw py::type_error("params['" + key + "'] must be a bool, int, float or str, got " +
                                 py::str(py::type::of(value).attr("__name__")).cast<std::string>());
        }

        std::uint64_t seedOf(const py::int_ &seed)
        {
            const py::int_ zero(0);
            const py::int_ most(std::numeric_limits<std::int64_t>::max());
            if (seed < zero || seed > most)
                throw py::value_error("seed must be 0 to 2**63 - 1, got " + py::repr(seed).cast<std::string>());
            return seed.cast<std::uint64_t>();
        }

        Plan planWith(const Scenario &scenario, const std::string &planner, const py::int_ &seed, double timeLimit,
                      const py::dict &params, bool simplify, const py::int_ &iterations)
        {
            PlanRequest request;
            request.planner = planner;
            request.seed = seedOf(seed);
            request.timeLimit = timeLimit;
            request.simplify = simplify;
            if (iterations < py::int_(0))
                throw py::value_error("iterations must be >= 0, got " + py::repr(iterations).cast<std::string>());
            request.maxIterations = iterations.cast<unsigned long>();
            for (const auto &[key, value] : params)
            {
                const std::string name = py::str(key).cast<std::string>();
                request.params.emplace_back(name, paramText(name, value));
            }
            try
            {
                const py::gil_scoped_release released;
                return planScenario(scenario, request);
            }
            catch (const ModelError &e)
            {
                throw py::value_error(e.what());
            }
            catch (const ompl::Exception &e)
            {
                // An unknown planner or parameter, a refused value, a bad time limit: the caller's mistake.
                throw py::value_error(e.what());
            }
        }
    }  // namespace

    void bindPlanning(py::module_ &m)
    {
        py::class_<PlanPair>(m, "PlanPair", "One pair's part of a plan.")
            .def_readonly("name", &PlanPair::name)
            .def_property_readonly("waypoints", [](const PlanPair &p) { return waypointArray(p.waypoints); },
                                   "an (n, 5) NumPy array, one row per waypoint: t (s), xi, yi, xj, yj (px)")
            .def("__repr__", [](const PlanPair &p) {
                return "<twinmcs.PlanPair '" + p.name + "': " + std::to_string(p.waypoints.size()) + " waypoints>";
            });

        py::class_<Plan>(m, "Plan", "A plan file's content (FORMATS.md section 2).")
            .def_property_readonly("status", [](const Plan &p) { return std::string(toString(p.status)); },
                                   "'exact', 'approximate', 'invalid_start', 'invalid_goal', 'timeout' or 'error'")
            .def_readonly("scenario", &Plan::scenario, "the scenario's name")
            .def_readonly("planner", &Plan::planner)
            .def_readonly("seed", &Plan::seed)
            .def_readonly("planning_time", &Plan::planningTime, "s")
            .def_readonly("message", &Plan::message, "why, for invalid_*, timeout and error (empty otherwise)")
            .def_readonly("pairs", &Plan::pairs, "the pairs' timed waypoints, as PlanPair values")
            .def_readonly("metrics", &Plan::metrics,
                          "per pair name, a dict of metric name to value (path_length, steps, turns, ...)")
            .def("save", &writePlanFile, py::arg("path"),
                 "Writes the plan file (FORMATS.md section 2) atomically: nothing partial is left on error.")
            .def("to_json", &writePlanJson, "The plan file's text.")
            .def("__repr__", [](const Plan &p) {
                return "<twinmcs.Plan " + p.planner + " on '" + p.scenario + "': " + toString(p.status) + ", " +
                       std::to_string(p.pairs.size()) + " pair(s)>";
            });

        m.def("load_plan", &readPlanFile, py::arg("path"),
              "Reads a plan file. Raises ValueError naming the file, key and reason, as 'twinmcs validate' does.");
        m.def("plan", &planWith, py::arg("scenario"), py::arg("planner") = "twin-mcs", py::arg("seed") = 1,
              py::arg("time_limit") = 10.0, py::arg("params") = py::dict(), py::arg("simplify") = true,
              py::arg("iterations") = 0,
              "Plans every pair of the scenario with the named planner, as 'twinmcs plan' does, and returns the Plan.\n"
              "The same seed gives the same plan, also when other threads plan at the same time (iterations > 0 makes\n"
              "anytime planners reproducible too). Planning releases the GIL. Outcomes (no path, invalid start, ...)\n"
              "are the plan's status; an unknown planner or parameter, a refused value, a time limit that is not\n"
              "positive or a negative seed raise ValueError.");
        m.def("planners", [] {
            std::vector<std::string> names;
            for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
                names.push_back(info.name);
            return names;
        }, "The planner names, as 'twinmcs planners' lists them.");
        m.def("planner_params", [](const std::string &name) {
            const PlannerInfo *info = nullptr;
            try
            {
                info = &PlannerRegistry::builtIn().find(name);
            }
            catch (const ompl::Exception &e)
            {
                throw py::value_error(e.what());
            }
            py::dict out;
            for (const PlannerParameter &p : declaredParameters(*info))
                out[py::str(p.name)] = py::dict(py::arg("default") = p.value, py::arg("range") = p.range);
            return out;
        }, py::arg("name"),
              "The parameters the planner declares: name -> {'default': value, 'range': OMPL's range hint}.");
    }
}  // namespace twinmcs
