// libFuzzer target: the NumPy .npy parser (core::parse_npy). Any input must either parse into an
// array whose values match its shape or throw core::InputError; anything else is a bug.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "urabench/core/error.hpp"
#include "urabench/core/npy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const urabench::core::NpyArray a = urabench::core::parse_npy(bytes, "fuzz.npy");
    std::size_t count = 1;
    for (std::size_t s : a.shape) count *= s;
    if (count != a.values.size()) std::abort();
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
