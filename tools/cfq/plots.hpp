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

// plot.py alone with `arguments` (cfq flow's --flow DIR, cfq map's DIRs): the figures. Returns 0, or 3 when
// it failed (said on stderr; the files it draws from are kept).
int draw_plots(const std::vector<std::string>& arguments, bool quiet);

// report.py --draw with `arguments` (an output directory; or --compare DIR OUT...): the figures and
// OUT/report.html. Returns 0, or 3 when either failed (a full disk, a missing folder; said on stderr, with
// how to draw them again from the records, which are kept).
int draw_figures_and_report(std::vector<std::string> arguments, bool quiet);

}  // namespace cfq::cli
