// Layer "upper" links nothing, yet includes lower's header and yaml-cpp's.
#include <yaml-cpp/yaml.h>

#include "lower/lower.hpp"
