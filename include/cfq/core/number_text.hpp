// A number as cfq's texts write it: `significant` significant digits, printf's %g (no trailing zeros, an
// exponent only for very large or small values). One formatter for the output files (10 digits) and the
// texts a person reads (6: tables, resolved settings).
#pragma once

#include <string>

namespace cfq::core {

[[nodiscard]] std::string number_text(double value, int significant = 6);

}  // namespace cfq::core
