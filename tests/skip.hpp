#pragma once
/// SIDESTEP_SKIP(message): ends the current test as skipped. It prints "SIDESTEP_SKIP: "
/// and the reason on stdout; CTest's SKIP_REGULAR_EXPRESSION (tests/CMakeLists.txt) turns
/// that line into a skip, so the test is listed as skipped with its reason, never passed.
#include <iostream>

#define SIDESTEP_SKIP(message)                                      \
  do {                                                              \
    std::cout << "SIDESTEP_SKIP: " << message << std::endl;         \
    return;                                                         \
  } while (false)
