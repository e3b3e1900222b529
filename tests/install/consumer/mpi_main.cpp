// Links the installed cfq::mpi and runs one MPI job's session: one rank, the writer.
#include <iostream>

#include "cfq/experiment/distributed.hpp"

int main() {
  const cfq::experiment::MpiSession session;
  std::cout << "cfq::mpi: rank " << session.rank() << " of " << session.size()
            << (session.writer() ? ", the writer" : "") << "\n";
  return session.writer() ? 0 : 1;
}
