// The one number formatter of cfq's texts (core/number_text): printf's %g at the given significant digits.
#include "cfq/core/number_text.hpp"

#include <catch2/catch.hpp>

using cfq::core::number_text;

TEST_CASE("number text: significant digits, no trailing zeros", "[core]") {
  CHECK(number_text(0.1) == "0.1");
  CHECK(number_text(22.5) == "22.5");
  CHECK(number_text(2.0 / 3.0) == "0.666667");  // 6 digits by default
  CHECK(number_text(14.171234567, 10) == "14.17123457");
  CHECK(number_text(1e-7) == "1e-07");
  CHECK(number_text(-3.0) == "-3");
}
