// SPDX-License-Identifier: BSD-3-Clause
// The table through which an optimiser declares its parameters in a planner's ParamSet
// (include/twinmcs/optimizers/OptimizerParameters.h): the rows' range hints, setters and getters reached by name,
// a refused value thrown again naming the owner, the parameter and the value, and the named choices of an
// enumeration; and the rows ModifiedCuckooSearch declares through it.
#define BOOST_TEST_MODULE test_optimizers_optimizer_parameters
#include <boost/test/unit_test.hpp>

#include <twinmcs/optimizers/ModifiedCuckooSearch.h>
#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <string>
#include <vector>

namespace ob = ompl::base;
using twinmcs::OptimizerParameters;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    enum class Shape
    {
        Round,
        Square,
        Star
    };

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    std::string valueOf(const ob::ParamSet &params, const std::string &name)
    {
        std::string value;
        BOOST_TEST_REQUIRE(params.getParam(name, value), name);
        return value;
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(rows_declare_parameters_with_their_range_hints)
{
    ob::ParamSet params;
    OptimizerParameters table(params, "Owner");
    unsigned int nests = 25;
    double alpha = 0.1;
    table.add<unsigned int>("nests", "3:1:1000", [&](unsigned int v) { nests = v; }, [&] { return nests; });
    table.add<double>("alpha", "0.01:0.01:1.", [&](double v) { alpha = v; }, [&] { return alpha; });

    BOOST_TEST(params.size() == 2u);
    BOOST_TEST_REQUIRE(params.hasParam("nests"));
    BOOST_TEST_REQUIRE(params.hasParam("alpha"));
    BOOST_TEST(params["nests"].getRangeSuggestion() == "3:1:1000");
    BOOST_TEST(params["alpha"].getRangeSuggestion() == "0.01:0.01:1.");
}

BOOST_AUTO_TEST_CASE(set_param_reaches_the_setter_and_get_param_the_getter)
{
    ob::ParamSet params;
    OptimizerParameters table(params, "Owner");
    unsigned int nests = 25;
    double alpha = 0.1;
    table.add<unsigned int>("nests", "3:1:1000", [&](unsigned int v) { nests = v; }, [&] { return nests; });
    table.add<double>("alpha", "0.01:0.01:1.", [&](double v) { alpha = v; }, [&] { return alpha; });

    BOOST_TEST(params.setParam("nests", "40"));
    BOOST_TEST(nests == 40u);
    BOOST_TEST(params.setParam("alpha", "0.375"));
    BOOST_TEST(alpha == 0.375);

    // The getter is what getParam reports, whatever changed the value.
    nests = 7;
    alpha = 0.25;
    BOOST_TEST(valueOf(params, "nests") == "7");
    BOOST_TEST(std::stod(valueOf(params, "alpha")) == 0.25);
}

BOOST_AUTO_TEST_CASE(a_refused_value_is_rethrown_naming_owner_parameter_and_value)
{
    ob::ParamSet params;
    OptimizerParameters table(params, "MyPlanner");
    unsigned int nests = 25;
    table.add<unsigned int>(
        "nests", "3:1:1000",
        [&](unsigned int v) {
            if (v < 3)
                throw ompl::Exception("Optimizer", "at least 3 nests");
            nests = v;
        },
        [&] { return nests; });

    bool thrown = false;
    try
    {
        params.setParam("nests", "2");
    }
    catch (const ompl::Exception &e)
    {
        thrown = true;
        const std::string what = e.what();
        BOOST_TEST(contains(what, "MyPlanner"), what);
        BOOST_TEST(contains(what, "nests = 2 refused: "), what);
        // The optimiser's own message follows.
        BOOST_TEST(contains(what, "at least 3 nests"), what);
        BOOST_TEST(what.find("MyPlanner") < what.find("nests = 2"), what);
    }
    BOOST_TEST(thrown);
    BOOST_TEST(nests == 25u);
    BOOST_TEST(valueOf(params, "nests") == "25");
}

BOOST_AUTO_TEST_CASE(a_choice_lists_its_names_and_sets_the_named_value)
{
    ob::ParamSet params;
    OptimizerParameters table(params, "Owner");
    Shape shape = Shape::Round;
    table.addChoice<Shape>("shape", {{"round", Shape::Round}, {"square", Shape::Square}, {"star", Shape::Star}},
                           [&](Shape s) { shape = s; }, [&] { return shape; });

    BOOST_TEST_REQUIRE(params.hasParam("shape"));
    BOOST_TEST(params["shape"].getRangeSuggestion() == "round,square,star");
    BOOST_TEST(valueOf(params, "shape") == "round");

    BOOST_TEST(params.setParam("shape", "star"));
    BOOST_TEST((shape == Shape::Star));
    BOOST_TEST(valueOf(params, "shape") == "star");
    BOOST_TEST(params.setParam("shape", "square"));
    BOOST_TEST((shape == Shape::Square));

    // The getter names whatever value the enumeration holds now.
    shape = Shape::Round;
    BOOST_TEST(valueOf(params, "shape") == "round");
}

BOOST_AUTO_TEST_CASE(an_unknown_choice_is_refused_naming_parameter_value_and_alternatives)
{
    ob::ParamSet params;
    OptimizerParameters table(params, "Owner");
    Shape shape = Shape::Square;
    table.addChoice<Shape>("shape", {{"round", Shape::Round}, {"square", Shape::Square}, {"star", Shape::Star}},
                           [&](Shape s) { shape = s; }, [&] { return shape; });

    bool thrown = false;
    try
    {
        params.setParam("shape", "oval");
    }
    catch (const ompl::Exception &e)
    {
        thrown = true;
        const std::string what = e.what();
        BOOST_TEST(contains(what, "Owner"), what);
        BOOST_TEST(contains(what, "shape"), what);
        BOOST_TEST(contains(what, "'oval'"), what);
        BOOST_TEST(contains(what, "round, square or star"), what);
    }
    BOOST_TEST(thrown);
    BOOST_TEST((shape == Shape::Square));
    BOOST_TEST(valueOf(params, "shape") == "square");
}

BOOST_AUTO_TEST_CASE(modified_cuckoo_search_declares_its_thirteen_parameters)
{
    twinmcs::ModifiedCuckooSearch mcs;
    ob::ParamSet params;
    OptimizerParameters table(params, "TwinMCS");
    mcs.declareParameters(table);

    std::vector<std::string> names;
    params.getParamNames(names);
    std::sort(names.begin(), names.end());
    std::vector<std::string> expected{"nests",          "max_iterations", "switching_probability", "switching_clamp",
                                      "alpha",          "beta",           "elr_coefficient",       "min_eggs",
                                      "max_eggs",       "max_redraws",    "alpha_update",          "switching_update",
                                      "local_walk_scale"};
    std::sort(expected.begin(), expected.end());
    BOOST_TEST(names == expected, boost::test_tools::per_element());

    // The rows reach the optimiser itself.
    BOOST_TEST(params.setParam("nests", "31"));
    BOOST_TEST(mcs.getNestCount() == 31u);
    BOOST_TEST(valueOf(params, "nests") == "31");
    BOOST_TEST(params.setParam("alpha_update", "decreasing"));
    BOOST_TEST((mcs.getAlphaUpdate() == twinmcs::ModifiedCuckooSearch::AlphaUpdate::Decreasing));
    BOOST_TEST(valueOf(params, "alpha_update") == "decreasing");
    BOOST_CHECK_THROW(params.setParam("nests", "2"), ompl::Exception);
    BOOST_TEST(mcs.getNestCount() == 31u);
}
