#include "tracker/isa.hpp"

namespace sidestep::tracker {

bool cpu_supports(Isa isa) {
  if (isa == Isa::baseline) return true;
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();  // idempotent; needed when called before constructors have run
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

Isa fastest_isa() {
  static const Isa fastest = cpu_supports(Isa::avx2) ? Isa::avx2 : Isa::baseline;  // asked once per process
  return fastest;
}

}  // namespace sidestep::tracker
