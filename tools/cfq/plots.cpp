#include "plots.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace cfq::cli {

namespace {

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::filesystem::path script_path(const std::string& script) {
  // The installed copy next to the program (PREFIX/bin/cfq -> PREFIX/share/cfq/SCRIPT), else the source
  // tree's.
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = self.parent_path().parent_path() / "share" / "cfq" / script;
    if (std::filesystem::exists(installed)) return installed;
  }
  return std::filesystem::path(CFQ_SOURCE_DIR) / "tools" / "cfq" / script;
}

std::string python_with_matplotlib() {
  std::vector<std::string> candidates;
  if (const char* chosen = std::getenv("CFQ_PYTHON")) candidates.emplace_back(chosen);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const std::string& python : candidates) {
    const std::string probe = shell_quoted(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

}  // namespace

int run_python_script(const std::string& script, const std::vector<std::string>& arguments) {
  const std::string python = python_with_matplotlib();
  if (python.empty()) {
    std::cerr << "cfq: no Python with matplotlib found (install python3-matplotlib, or set CFQ_PYTHON); "
                 "nothing drawn\n";
    return -1;
  }
  std::string command = shell_quoted(python) + " " + shell_quoted(script_path(script).string());
  for (const std::string& argument : arguments) {
    command += ' ';  // appended apart: GCC 12 warns falsely (-Wrestrict) on " " + std::string
    command += shell_quoted(argument);
  }
  std::cout.flush();  // what the command printed so far comes before the script's lines
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status)
                                           : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

namespace {

bool run_drawing(const std::string& script, std::vector<std::string> arguments, bool quiet,
                 const std::string& what) {
  if (quiet) arguments.emplace_back("--quiet");
  const int status = run_python_script(script, arguments);
  if (status > 0) std::cerr << "cfq: " << what << " failed\n";
  return status <= 0;  // -1: no Python with matplotlib, said already; the records are all there is to have
}

}  // namespace

int draw_plots(const std::vector<std::string>& arguments, bool quiet) {
  return run_drawing("plot.py", arguments, quiet, "drawing the figures") ? 0 : 3;
}

int draw_figures_and_report(std::vector<std::string> arguments, bool quiet) {
  // One Python draws both (report.py --draw), each map file read once: a 4-variant run's figures took 19 % of
  // its learning time on lab_ipa as two scripts (issue 34's budget is 15 %).
  arguments.emplace_back("--draw");
  if (run_drawing("report.py", arguments, quiet, "drawing the figures and the report")) return 0;
  // The records are written and complete (docs/reliability.md): only the pictures are missing.
  const bool compared = arguments.front() == "--compare";
  const std::string out = compared ? arguments.at(1) : arguments.front();
  std::cerr << "cfq: the records in " << out << " are kept; `cfq report " << (compared ? "GROUND" : out)
            << "` draws the figures and the report again" << (compared ? " for each ground's folder" : "")
            << "\n";
  return 3;
}

}  // namespace cfq::cli
