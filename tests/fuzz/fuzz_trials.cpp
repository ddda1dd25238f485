// Fuzz target: the experiment output readers: trials.jsonl (bench::read_trials_file, as
// merge and --resume read it) and experiment.json (bench::read_specs_file). Input: the two
// files, separated by a line "#--".
#include "bench/experiment/experiment_record.hpp"
#include "core/input_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sidestep;
  const auto p = fuzz::parts(data, size, 2);
  try {
    bench::read_trials_file(fuzz::scratch_file("trials.jsonl", p[0]));
  } catch (const InputError&) {
  }
  try {
    bench::read_specs_file(fuzz::scratch_file("experiment.json", p[1]));
  } catch (const InputError&) {
  }
  return 0;
}
