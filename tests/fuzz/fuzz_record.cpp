// Fuzz target: the sidestep-record JSONL reader (bench::read_sidestep_jsonl), and the
// self-built background map of `track --background self` on what it read.
#include "bench/logs/replay.hpp"
#include "bench/logs/replay_readers.hpp"
#include "core/input_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sidestep;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bench::ReplayLog log = bench::read_sidestep_jsonl(fuzz::scratch_file("record.jsonl", text));
    bench::build_background_from_log(log);
  } catch (const InputError&) {
  }
  return 0;
}
