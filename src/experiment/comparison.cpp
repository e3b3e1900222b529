#include "cfq/experiment/comparison.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// A variant's greedy evaluation as the last CSV fields and table cells; empty for a variant without one.
void append_greedy(const VariantResult& v, std::ostringstream& csv, std::ostringstream& md) {
  if (v.scenario.experiment.evaluation == 0) {
    csv << ",,,";
    md << " - | - |";
    return;
  }
  const MeanError time = evaluation_mean(v, &EpisodeMeans::time);
  const MeanError reached = evaluation_mean(v, &EpisodeMeans::reached_goal);
  csv << ',' << number(time.mean) << ',' << number(time.error) << ',' << number(reached.mean);
  char cells[96];
  std::snprintf(cells, sizeof cells, " %.1f +- %.1f | %.0f%% |", time.mean, time.error, 100.0 * reached.mean);
  md << cells;
}

}  // namespace

void write_comparison(const std::vector<GroundResult>& grounds, const std::filesystem::path& dir) {
  // The greedy columns only when some variant ran experiment.evaluation's greedy episodes after learning.
  bool evaluated = false;
  for (const GroundResult& g : grounds) {
    for (const VariantResult& v : g.result.variants)
      evaluated = evaluated || v.scenario.experiment.evaluation > 0;
  }
  std::ostringstream csv;
  std::ostringstream md;
  csv << "ground,variant,algorithm,mean_time_s,mean_time_s_stderr,collisions,collisions_stderr,restarts,"
         "restarts_stderr,mean_steps,mean_steps_stderr,mean_return,mean_return_stderr,reached_goal,reached_"
         "goal_stderr"
      << (evaluated ? ",greedy_time_s,greedy_time_s_stderr,greedy_reached_goal" : "") << '\n';
  md << "| ground | variant | algorithm | time to goal (s) | collisions per episode | restarts per episode | "
        "steps per episode | return | reached the goal |"
     << (evaluated ? " greedy time to goal (s) | greedy reached the goal |" : "") << '\n'
     << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |" << (evaluated ? " ---: | ---: |" : "")
     << '\n';
  for (const GroundResult& g : grounds) {
    for (const VariantResult& v : g.result.variants) {
      const MeanError time = final_mean(v, &EpisodeMeans::time);
      const MeanError collisions = final_mean(v, &EpisodeMeans::collisions);
      const MeanError steps = final_mean(v, &EpisodeMeans::steps);
      const MeanError restarts = final_mean(v, &EpisodeMeans::restarts);
      const MeanError reward = final_mean(v, &EpisodeMeans::reward);
      const MeanError reached = final_mean(v, &EpisodeMeans::reached_goal);
      const std::string algorithm = v.scenario.learning.algorithm;
      // Quoted where a name holds a comma (a sweep point's, "cfq-16,n_min=5"), as every CSV of cfq is.
      csv << csv_field(g.ground) << ',' << csv_field(v.scenario.variant) << ',' << algorithm << ','
          << number(time.mean) << ',' << number(time.error) << ',' << number(collisions.mean) << ','
          << number(collisions.error) << ',' << number(restarts.mean) << ',' << number(restarts.error) << ','
          << number(steps.mean) << ',' << number(steps.error) << ',' << number(reward.mean) << ','
          << number(reward.error) << ',' << number(reached.mean) << ',' << number(reached.error);
      char row[512];
      std::snprintf(row, sizeof row,
                    "| %s | %s | %s | %.1f +- %.1f | %.2f +- %.2f | %.2f +- %.2f | %.0f +- %.0f | %.1f +- "
                    "%.1f | %.0f%% |",
                    g.ground.c_str(), v.scenario.variant.c_str(), algorithm.c_str(), time.mean, time.error,
                    collisions.mean, collisions.error, restarts.mean, restarts.error, steps.mean, steps.error,
                    reward.mean, reward.error, 100.0 * reached.mean);
      md << row;
      if (evaluated) append_greedy(v, csv, md);
      csv << '\n';
      md << '\n';
    }
  }
  core::write_file_atomically(dir / "compare.csv", csv.str());
  core::write_file_atomically(dir / "compare.md", md.str());
}

}  // namespace cfq::experiment
