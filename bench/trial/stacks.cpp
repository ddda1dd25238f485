// The built-in navigation stacks, by name.
#include "bench/trial/stack.hpp"
#include "bench/trial/stack_baseline.hpp"
#include "bench/trial/stack_direct.hpp"
#include "bench/trial/stack_proposed.hpp"

namespace sidestep::bench {

StackRegistry builtin_stacks() {
  StackRegistry r;
  r.add("proposed", make_proposed_stack);
  r.add("proposed-paper", make_proposed_stack, "paper");
  r.add("baseline", make_baseline_stack);
  r.add("direct", make_direct_stack);
  return r;
}

}  // namespace sidestep::bench
