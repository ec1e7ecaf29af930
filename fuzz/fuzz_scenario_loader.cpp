// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the bytes are a scenario file for parseScenario(). Parsed, or refused with ScenarioError,
// is the contract (fuzzScenarioInput()); anything else aborts, and so does every sanitizer report.
#include "FuzzHarness.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try
    {
        twinmcs::fuzzScenarioInput(std::string(reinterpret_cast<const char *>(data), size));
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "fuzz_scenario_loader: contract broken: %s: %s\n", typeid(e).name(), e.what());
        std::abort();
    }
    return 0;
}
