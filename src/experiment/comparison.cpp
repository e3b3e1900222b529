#include "cfq/experiment/comparison.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/number_text.hpp"
#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

namespace {

// A variant's greedy evaluation as the last CSV fields and table cells; empty for a variant without one.
void append_greedy(const VariantResult& v, std::ostringstream& csv, std::ostringstream& md) {
  if (v.scenario.experiment.evaluation == 0) {
    csv << ",,,,";
    md << " - | - | - |";
    return;
  }
  const MeanError time = evaluation_mean(v, &EpisodeMeans::time);
  const MeanError reached = evaluation_mean(v, &EpisodeMeans::reached_goal);
  const MeanError success = evaluation_mean(v, &EpisodeMeans::success);
  csv << ',' << core::number_text(time.mean) << ',' << core::number_text(time.error) << ','
      << core::number_text(reached.mean) << ',' << core::number_text(success.mean);
  char cells[128];
  std::snprintf(cells, sizeof cells, " %.1f +- %.1f | %s | %s |", time.mean, time.error,
                share_text(reached.mean).c_str(), share_text(success.mean).c_str());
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
         "goal_stderr,success,success_stderr,contacts,contacts_stderr,contact_time,spl,sct,stuck"
      << (evaluated ? ",greedy_time_s,greedy_time_s_stderr,greedy_reached_goal,greedy_success" : "") << '\n';
  md << "| ground | variant | algorithm | time to goal (s) | collisions per episode | restarts per episode | "
        "steps per episode | return | reached the goal | success (no contact) | contacts per episode | SCT |"
     << (evaluated ? " greedy time to goal (s) | greedy reached the goal | greedy success |" : "") << '\n'
     << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
     << (evaluated ? " ---: | ---: | ---: |" : "") << '\n';
  for (const GroundResult& g : grounds) {
    for (const VariantResult& v : g.result.variants) {
      const auto final = [&v](double EpisodeMeans::*member) { return final_mean(v, member); };
      const MeanError time = final(&EpisodeMeans::time);
      const MeanError collisions = final(&EpisodeMeans::collisions);
      const MeanError steps = final(&EpisodeMeans::steps);
      const MeanError restarts = final(&EpisodeMeans::restarts);
      const MeanError reward = final(&EpisodeMeans::reward);
      const MeanError reached = final(&EpisodeMeans::reached_goal);
      const MeanError success = final(&EpisodeMeans::success);
      const MeanError contacts = final(&EpisodeMeans::contacts);
      const std::string algorithm = v.scenario.learning.algorithm;
      // Quoted where a name holds a comma (a sweep point's, "cfq-16,n_min=5"), as every CSV of cfq is.
      csv << csv_field(g.ground) << ',' << csv_field(v.scenario.variant) << ',' << algorithm;
      for (const MeanError& m : {time, collisions, restarts, steps, reward, reached, success, contacts})
        csv << ',' << core::number_text(m.mean) << ',' << core::number_text(m.error);
      csv << ',' << core::number_text(final(&EpisodeMeans::contact_time).mean) << ','
          << core::number_text(final(&EpisodeMeans::spl).mean) << ','
          << core::number_text(final(&EpisodeMeans::sct).mean) << ','
          << core::number_text(final(&EpisodeMeans::stuck).mean);
      char row[512];
      std::snprintf(row, sizeof row,
                    "| %s | %s | %s | %.1f +- %.1f | %.2f +- %.2f | %.2f +- %.2f | %.0f +- %.0f | %.1f +- "
                    "%.1f | %s | %s | %.2f +- %.2f | %.3f |",
                    g.ground.c_str(), v.scenario.variant.c_str(), algorithm.c_str(), time.mean, time.error,
                    collisions.mean, collisions.error, restarts.mean, restarts.error, steps.mean, steps.error,
                    reward.mean, reward.error, share_text(reached.mean).c_str(),
                    share_text(success.mean).c_str(), contacts.mean, contacts.error,
                    final(&EpisodeMeans::sct).mean);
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
