// The `strata` executable: everything happens in runStrata so it can be tested in process.
#include "Cli.hpp"

#include <iostream>

int main(int argc, char** argv) { return strata::cli::runStrata(argc, argv, std::cout, std::cerr); }
