// Drawing the figures of an output directory with tools/plot.py, when a Python with matplotlib is there.
#pragma once

#include <string>
#include <vector>

namespace cfq::cli {

// Finds a Python that imports matplotlib ($CFQ_PYTHON, then Debian's /usr/bin/python3, then python3 on PATH)
// and runs plot.py with `arguments` (an output directory; or --compare DIR OUT...), which prints the figures'
// paths. Says so on stderr when no such Python is found.
void draw_plots(const std::vector<std::string>& arguments, bool quiet);

}  // namespace cfq::cli
