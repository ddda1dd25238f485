// The built-in navigation stacks, by name.
#include "bench/stack.hpp"
#include "bench/stack_direct.hpp"

namespace sidestep::bench {

StackRegistry builtin_stacks() {
  StackRegistry r;
  r.add("direct", make_direct_stack);
  return r;
}

}  // namespace sidestep::bench
