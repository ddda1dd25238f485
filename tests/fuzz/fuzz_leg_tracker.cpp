// Fuzz target: the leg_tracker reader (bench::read_leg_tracker): meta.json, one scans CSV,
// odom.csv and the ground-truth CSV. Input: those four files, separated by lines "#--".
#include "bench/logs/replay_readers.hpp"
#include "core/input_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sidestep;
  const auto p = fuzz::parts(data, size, 4);
  fuzz::scratch_file("meta.json", p[0]);
  bench::LegTrackerInputs in;
  in.input = fuzz::scratch_file("scans_000.csv", p[1]);
  in.meta = fuzz::scratch_dir() / "meta.json";
  if (!p[2].empty()) in.odom = fuzz::scratch_file("odom.csv", p[2]);
  if (!p[3].empty()) in.gt = fuzz::scratch_file("gt.csv", p[3]);
  try {
    bench::read_leg_tracker(in);
  } catch (const InputError&) {
  }
  return 0;
}
