// the libFuzzer entry point every target in tests/fuzz defines, and the check its oracles use
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

/// Runs one input (data[0..size), any bytes) through the code under test; returns 0. A crash,
/// a sanitizer report or a failed fuzzCheck() is a finding; a clear rejection is not.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace bondsim::fuzz {

/// Aborts with "fuzz check failed: <what>" on stderr when `ok` is false, so that libFuzzer
/// (and the standalone driver's ctest) report the input as a finding.
void fuzzCheck(bool ok, std::string_view what);

}  // namespace bondsim::fuzz
