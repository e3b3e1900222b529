// The figures, the HTML report and the replays of an output directory are drawn by Python scripts beside the
// program (tools/cfq/plot.py, report.py, replay.py; installed in PREFIX/share/cfq), when a Python with
// matplotlib is there.
#pragma once

#include <string>
#include <vector>

namespace cfq::cli {

// Finds a Python that imports matplotlib ($CFQ_PYTHON, then Debian's /usr/bin/python3, then python3 on PATH)
// and runs the script `script` (plot.py, report.py, replay.py) with `arguments`. Returns its exit code, or -1
// when no such Python is found (said on stderr).
int run_python_script(const std::string& script, const std::vector<std::string>& arguments);

// plot.py with `arguments` (an output directory; or --compare DIR OUT...), which prints the figures' paths;
// says on stderr when it failed.
void draw_plots(const std::vector<std::string>& arguments, bool quiet);

// report.py with `arguments` (an output directory; or --compare DIR OUT...): OUT/report.html, one page.
void write_report(const std::vector<std::string>& arguments, bool quiet);

}  // namespace cfq::cli
