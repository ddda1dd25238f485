// Fuzz target: the CARMEN log reader (bench::read_carmen). Input: the log text.
#include "bench/logs/replay_readers.hpp"
#include "core/input_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sidestep;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    bench::read_carmen(fuzz::scratch_file("log.carmen", text));
  } catch (const InputError&) {
  }
  return 0;
}
