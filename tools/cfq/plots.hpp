// Drawing the figures of an output directory with tools/plot.py, when a Python with matplotlib is there.
#pragma once

#include <filesystem>

namespace cfq::cli {

// Finds a Python that imports matplotlib ($CFQ_PYTHON, then Debian's /usr/bin/python3, then python3 on PATH) and
// runs plot.py on `out`, which prints the paths of the figures. Says so on stderr when none is found.
void draw_plots(const std::filesystem::path& out, bool quiet);

}  // namespace cfq::cli
