// libFuzzer entry point of one target, chosen at build time by ACCELNAV_FUZZ_TARGET: a
// broken promise is reported on stderr and turned into a crash, so libFuzzer saves the
// input exactly as it does for a sanitizer report.

#include "fuzz_checks.h"

#include <cstdio>
#include <cstdlib>

namespace {

const accelnav::fuzz::FuzzTarget* g_target = nullptr;

} // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/)
{
    g_target = accelnav::fuzz::findFuzzTarget(ACCELNAV_FUZZ_TARGET);
    if (g_target == nullptr) {
        std::fprintf(stderr, "accelnav fuzz: no target named '%s'\n", ACCELNAV_FUZZ_TARGET);
        std::abort();
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const accelnav::fuzz::FuzzVerdict verdict = g_target->check(std::span<const std::uint8_t>(data, size));
    if (!verdict.violations.empty()) {
        std::fprintf(stderr, "accelnav fuzz %s: %zu broken promise(s):\n", g_target->name, verdict.violations.size());
        for (const std::string& violation : verdict.violations)
            std::fprintf(stderr, "  %s\n", violation.c_str());
        std::abort();
    }
    return 0;
}
