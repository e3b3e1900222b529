#include "cfq/core/number_text.hpp"

#include <cstdio>

namespace cfq::core {

std::string number_text(double value, int significant) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", significant, value);
  return text;
}

}  // namespace cfq::core
