// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE scenario_loader
#include <boost/test/unit_test.hpp>
BOOST_AUTO_TEST_CASE(placeholder) {}
