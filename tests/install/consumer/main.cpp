// Loads a scenario through the installed library and prints its lattice size.
#include <iostream>

#include "cfq/discretisation/lattice.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/scenario/loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto scenarios = cfq::experiment::load_scenarios(argv[1]);
  const auto lattice = cfq::discretisation::Lattice::from(scenarios.front());
  std::cout << "cells " << lattice.num_cells() << "\n";
  return 0;
}
