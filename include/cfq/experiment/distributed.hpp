// An experiment over the ranks of an MPI job (`mpirun -np N cfq run FILE`; docs/cluster.md). Every rank plans
// the same jobs (rank 0 first, as the writer, then the others as readers), runs the jobs whose index is its
// rank modulo N over its own threads, persisting each as it ends, and sends its outcomes to rank 0, which
// assembles the result and writes the outputs. The outputs are the same bytes whatever N and the thread count
// (timing aside): the jobs, their seeds and their records do not depend on who runs them. A rank that fails
// makes every rank fail (no rank waits for a dead one): the failed rank throws its own error, the others
// RankFailure.
#pragma once

#include <stdexcept>
#include <vector>

#include "cfq/experiment/runner.hpp"

namespace cfq::experiment {

// The MPI environment of this process, initialised for as long as it lives (MPI_Init_thread .. MPI_Finalize).
class MpiSession {
 public:
  // True when this process was started by mpirun, mpiexec or srun: only then does cfq initialise MPI, so that
  // a plain `cfq run` behaves as without MPI.
  [[nodiscard]] static bool launched_by_mpi();

  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool writer() const { return rank_ == 0; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

// Another rank failed; its own message is on its stderr.
class RankFailure : public std::runtime_error {
 public:
  explicit RankFailure(int failed_ranks)
      : std::runtime_error(std::to_string(failed_ranks) + " other rank(s) failed; their errors are above") {}
};

// The experiment over every rank of `session`. The result is complete on rank 0 (the writer); on the other
// ranks it holds only what they ran.
[[nodiscard]] ExperimentResult run_experiment_distributed(const std::vector<scenario::Scenario>& variants,
                                                          const RunnerOptions& options,
                                                          const MpiSession& session);

}  // namespace cfq::experiment
