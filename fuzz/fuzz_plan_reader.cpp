// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the bytes are a plan file for readPlanJson(), the reader behind `twinmcs validate`; a plan
// that is read is also written and read again, and checked by PlanValidator against paper-static-8 (or
// paper-dynamic-8, if it names that scenario). The contract is fuzzPlanInput()'s; anything else aborts, and
// so does every sanitizer report. Run it from the repository root, where it finds scenarios/.
#include "FuzzHarness.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <typeinfo>

namespace
{
    std::unique_ptr<const twinmcs::PlanFuzzContext> context;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    try
    {
        context = std::make_unique<const twinmcs::PlanFuzzContext>(".");
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "fuzz_plan_reader: run it from the repository root: %s\n", e.what());
        std::exit(2);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try
    {
        twinmcs::fuzzPlanInput(std::string(reinterpret_cast<const char *>(data), size), *context);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "fuzz_plan_reader: contract broken: %s: %s\n", typeid(e).name(), e.what());
        std::abort();
    }
    return 0;
}
