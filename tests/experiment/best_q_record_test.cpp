// experiment/best_q_record: one Best-Q run's mean steps on disk, checked as run records are.
#include "cfq/experiment/best_q_record.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "support/temp_dir.hpp"

using namespace cfq;

TEST_CASE("Best-Q record: written and read back, refused when edited or another run's",
          "[experiment][best_q]") {
  test::TempDir dir;
  const auto file = dir.path() / "best-q-0.txt";
  experiment::save_best_q_record(63.5, 42, 0, file);
  CHECK(experiment::load_best_q_record(42, 0, file).mean_steps == 63.5);
  CHECK_FALSE(experiment::load_best_q_record(42, 0, dir.path() / "absent.txt").mean_steps);
  CHECK(experiment::load_best_q_record(42, 1, file).problem.size() > 0);             // another run's record
  CHECK_THROWS_AS(experiment::load_best_q_record(43, 0, file), std::runtime_error);  // another configuration
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  text[text.find("63.5")] = '7';
  dir.write("best-q-0.txt", text);
  const experiment::LoadedBestQ edited = experiment::load_best_q_record(42, 0, file);
  CHECK_FALSE(edited.mean_steps);
  CHECK_FALSE(edited.problem.empty());
}
