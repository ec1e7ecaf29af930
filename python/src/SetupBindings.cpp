// SPDX-License-Identifier: BSD-3-Clause
// A scenario made ready for OMPL, in Python: the exact state validity and the certified motion check that every
// planner uses, on poses given as robot placements.
#include "Bindings.h"

#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/base/ScopedState.h>

#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

namespace py = pybind11;

namespace twinmcs
{
    namespace
    {
        /** One pair's robots: (xi, yi, xj, yj), px. */
        using Placement = std::array<double, 4>;

        /** Writes the pairs' placements (one per pair, in scenario order) and the time into `state`. */
        void writeState(const ScenarioSetup &setup, const std::vector<Placement> &pairs, double t,
                        ompl::base::State *state)
        {
            const PairStateView &view = setup.view();
            if (pairs.size() != view.pairCount())
                throw py::value_error("scenario '" + setup.scenario().name() + "' has " +
                                      std::to_string(view.pairCount()) + " pair(s), got placements of " +
                                      std::to_string(pairs.size()));
            PairStateView::Poses poses;
            for (std::size_t k = 0; k < pairs.size(); ++k)
                poses[k] = PairPose::fromPlacement({Vec2(pairs[k][0], pairs[k][1]), Vec2(pairs[k][2], pairs[k][3])});
            view.write(poses, state);
            view.setTime(state, t);
        }

        /** Inside the space's bounds and valid: what is_valid() answers. */
        bool validState(const ompl::base::SpaceInformation &si, const ompl::base::State *state)
        {
            return si.satisfiesBounds(state) && si.isValid(state);
        }

        std::vector<Placement> placementsOf(const ScenarioSetup &setup, const ompl::base::State *state)
        {
            PairStateView::Poses poses;
            setup.view().read(state, poses);
            std::vector<Placement> out;
            for (std::size_t k = 0; k < setup.view().pairCount(); ++k)
            {
                const Vec2 i = poses[k].robotI(), j = poses[k].robotJ();
                out.push_back({i.x(), i.y(), j.x(), j.y()});
            }
            return out;
        }
    }  // namespace

    void bindSetup(py::module_ &m)
    {
        py::class_<ScenarioSetup>(m, "Setup",
                                  "A scenario made ready for OMPL: its joint state space of all pairs (among moving\n"
                                  "obstacles with time), the exact validity checker (touching is a collision) and the\n"
                                  "certified motion validator every planner uses. States are given as placements:\n"
                                  "one (xi, yi, xj, yj) per pair in scenario order, px, and a time t (s) that only\n"
                                  "counts among moving obstacles.")
            .def(py::init<const Scenario &>(), py::arg("scenario"))
            .def_property_readonly("timed", &ScenarioSetup::timed, "True if the scenario has moving obstacles")
            .def_property_readonly("horizon", &ScenarioSetup::horizon, "the latest time a space-time plan may reach, s")
            .def_property_readonly("dimension", [](const ScenarioSetup &s) {
                return s.spaceInformation()->getStateDimension();
            }, "the dimension of the joint state space")
            .def("start", [](const ScenarioSetup &s) { return placementsOf(s, s.startState().get()); },
                 "the pairs' start placements")
            .def("goal", [](const ScenarioSetup &s) { return placementsOf(s, s.goalState().get()); },
                 "the pairs' goal placements")
            .def("is_valid", [](const ScenarioSetup &s, const std::vector<Placement> &pairs, double t) {
                ompl::base::ScopedState<> state(s.spaceInformation());
                writeState(s, pairs, t, state.get());
                return validState(*s.spaceInformation(), state.get());
            }, py::arg("pairs"), py::arg("t") = 0.0,
                 "True if the pairs at these placements (at time t) are inside the world, clear of every obstacle and\n"
                 "of each other, and each stick's robots are as far apart as the stick allows.")
            .def("check_motion", [](const ScenarioSetup &s, const std::vector<Placement> &from, double t0,
                                    const std::vector<Placement> &to, double t1) {
                ompl::base::ScopedState<> a(s.spaceInformation()), b(s.spaceInformation());
                writeState(s, from, t0, a.get());
                writeState(s, to, t1, b.get());
                const ompl::base::SpaceInformationPtr &si = s.spaceInformation();
                const py::gil_scoped_release released;
                return validState(*si, a.get()) && si->satisfiesBounds(b.get()) && si->checkMotion(a.get(), b.get());
            }, py::arg("from_pairs"), py::arg("t0"), py::arg("to_pairs"), py::arg("t1"),
                 "True if both states are valid (is_valid) and the motion between them (OMPL's interpolation: the stick centre straight, the\n"
                 "heading along the shorter arc, the separation linearly) is valid at every instant, certified.");
    }
}  // namespace twinmcs
