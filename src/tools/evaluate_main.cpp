// evaluate: the thesis' experiment and the robot scenario suite on the fusion core (see `evaluate --help`).
// No ROS master needed.
#include <iostream>
#include <string>
#include <vector>

#include "reliability_fusion/evaluation/evaluate_cli.h"

int main(int argc, char** argv)
{
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return reliability_fusion::evaluateMain(args, std::cout, std::cerr);
}
