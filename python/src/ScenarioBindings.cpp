// SPDX-License-Identifier: BSD-3-Clause
// Scenarios in Python: load_scenario, parse_scenario, Scenario and Obstacle (read-only views).
#include "Bindings.h"

#include <twinmcs/io/InputError.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/Scenario.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <tuple>
#include <vector>

namespace py = pybind11;

namespace twinmcs
{
    namespace
    {
        const char *shapeName(Obstacle::Shape shape)
        {
            switch (shape)
            {
                case Obstacle::Shape::Circle:
                    return "circle";
                case Obstacle::Shape::Rectangle:
                    return "rectangle";
                case Obstacle::Shape::Polygon:
                    return "polygon";
            }
            return "unknown";
        }

        py::tuple placementTuple(const PairPlacement &p)
        {
            return py::make_tuple(p.i.x(), p.i.y(), p.j.x(), p.j.y());
        }

        /** The pair of `scenario` named `pair`. @throws KeyError if it has none. */
        const PairSpec &specOf(const Scenario &scenario, const std::string &pair)
        {
            for (const PairSpec &p : scenario.pairs())
                if (p.name() == pair)
                    return p;
            throw py::key_error("scenario '" + scenario.name() + "' has no pair '" + pair + "'");
        }

        py::array_t<double> outlineArray(const std::vector<Vec2> &points)
        {
            py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(2)});
            auto view = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < points.size(); ++k)
            {
                view(k, 0) = points[k].x();
                view(k, 1) = points[k].y();
            }
            return out;
        }
    }  // namespace

    void bindScenario(py::module_ &m)
    {
        // Input and model errors carry the file, key path and reason in their text, as the command line shows.
        py::register_exception_translator([](std::exception_ptr p) {
            try
            {
                if (p)
                    std::rethrow_exception(p);
            }
            catch (const InputError &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
            catch (const ModelError &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
        });

        py::class_<Obstacle>(m, "Obstacle", "An obstacle of a scenario (FORMATS.md section 1); lengths in px, angles in rad.")
            .def_property_readonly("shape", [](const Obstacle &o) { return shapeName(o.shape()); },
                                   "'circle', 'rectangle' or 'polygon'")
            .def_property_readonly("center", [](const Obstacle &o) { return py::make_tuple(o.center().x(), o.center().y()); },
                                   "(x, y) of the reference point at t = 0, px")
            .def_property_readonly("radius", &Obstacle::radius, "circle radius, px (0 for other shapes)")
            .def_property_readonly("size", [](const Obstacle &o) { return py::make_tuple(o.size().x(), o.size().y()); },
                                   "(width, height) of a rectangle, px")
            .def_property_readonly("angle", &Obstacle::angle, "rotation of a rectangle, rad")
            .def_property_readonly("outline", [](const Obstacle &o) { return outlineArray(o.outline()); },
                                   "the boundary at t = 0 as an (n, 2) array of px (a circle's is empty)")
            .def_property_readonly("moving", [](const Obstacle &o) { return !o.motion().isStatic(); },
                                   "True if the obstacle moves")
            .def("__repr__", [](const Obstacle &o) {
                return std::string("<twinmcs.Obstacle ") + shapeName(o.shape()) + (o.motion().isStatic() ? "" : " moving") + ">";
            });

        py::class_<Scenario>(m, "Scenario", "A scenario file's world, robots, stick and pairs (FORMATS.md section 1).")
            .def_property_readonly("name", &Scenario::name)
            .def_property_readonly("pairs", [](const Scenario &s) {
                std::vector<std::string> names;
                for (const PairSpec &p : s.pairs())
                    names.push_back(p.name());
                return names;
            }, "the pair names, in file order")
            .def_property_readonly("bounds", [](const Scenario &s) {
                const WorldBounds &b = s.bounds();
                return std::make_tuple(b.xmin(), b.ymin(), b.xmax(), b.ymax());
            }, "(xmin, ymin, xmax, ymax) of the world, px")
            .def_property_readonly("obstacles", &Scenario::obstacles, "the obstacles, as Obstacle values")
            .def_property_readonly("robot_radius", [](const Scenario &s) { return s.robot().radius(); }, "px")
            .def_property_readonly("max_speed", [](const Scenario &s) { return s.robot().maxSpeed(); }, "a robot centre's top speed, px/s")
            .def_property_readonly("stick_length", [](const Scenario &s) { return s.stick().length(); }, "px")
            .def_property_readonly("stick_width", [](const Scenario &s) { return s.stick().width(); }, "px")
            .def_property_readonly("goal_tolerance", &Scenario::goalTolerance, "px")
            .def_property_readonly("has_moving_obstacles", &Scenario::hasMovingObstacles)
            .def("start", [](const Scenario &s, const std::string &pair) { return placementTuple(specOf(s, pair).start()); },
                 py::arg("pair"), "(xi, yi, xj, yj) of the pair's robots at the start, px")
            .def("goal", [](const Scenario &s, const std::string &pair) { return placementTuple(specOf(s, pair).goal()); },
                 py::arg("pair"), "(xi, yi, xj, yj) of the pair's robots at the goal, px")
            .def("__repr__", [](const Scenario &s) {
                return "<twinmcs.Scenario '" + s.name() + "': " + std::to_string(s.obstacles().size()) + " obstacles, " +
                       std::to_string(s.pairs().size()) + " pair(s)>";
            });

        m.def("load_scenario", &loadScenario, py::arg("path"),
              "Reads a scenario file (YAML or JSON). Raises ValueError naming the file, key and reason, as "
              "'twinmcs plan' does.");
        m.def("parse_scenario", &parseScenario, py::arg("text"), py::arg("source_name") = "<string>",
              "Parses scenario text (YAML or JSON); messages name source_name. Raises ValueError as load_scenario.");
    }
}  // namespace twinmcs
