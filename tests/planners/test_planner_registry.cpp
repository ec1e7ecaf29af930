// SPDX-License-Identifier: BSD-3-Clause
// PlannerRegistry: names found as users type them, and refused with the known names.
#define BOOST_TEST_MODULE test_planners_planner_registry
#include <boost/test/unit_test.hpp>

#include <twinmcs/planners/PlannerRegistry.h>

#include <ompl/util/Exception.h>

#include <string>

using twinmcs::PlannerInfo;
using twinmcs::PlannerRegistry;

BOOST_AUTO_TEST_CASE(names_are_found_trimmed_and_in_either_case)
{
    const PlannerRegistry &registry = PlannerRegistry::builtIn();
    BOOST_TEST(registry.find("RRTConnect").name == "rrtconnect");
    BOOST_TEST(registry.find("  Twin-MCS\t").name == "twin-mcs");
    BOOST_TEST(registry.contains(" SDA "));
    BOOST_TEST(!registry.contains("rrt connect"));
}

BOOST_AUTO_TEST_CASE(an_unknown_name_is_refused_naming_it_and_the_known_ones_without_our_function_names)
{
    try
    {
        (void)PlannerRegistry::builtIn().find("rrt-connect");
        BOOST_FAIL("an unknown planner was found");
    }
    catch (const ompl::Exception &e)
    {
        const std::string what = e.what();
        BOOST_TEST(what.rfind("unknown planner 'rrt-connect'; known planners: rrt, rrtconnect,", 0) == 0, what);
        BOOST_TEST(what.find("PlannerRegistry") == std::string::npos, what);
    }
}

BOOST_AUTO_TEST_CASE(a_name_that_differs_only_in_case_cannot_be_registered_twice)
{
    PlannerRegistry registry;
    const auto make = PlannerRegistry::builtIn().find("rrt").make;
    registry.add(PlannerInfo{"mine", "first", false, true, make, false});
    BOOST_CHECK_THROW(registry.add(PlannerInfo{" MINE", "second", false, true, make, false}), ompl::Exception);
    BOOST_CHECK_THROW(registry.add(PlannerInfo{"  ", "blank", false, true, make, false}), ompl::Exception);
    BOOST_TEST(registry.planners().size() == 1u);
}
