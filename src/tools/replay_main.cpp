// replay: offline fusion of a per-frame score CSV (see `replay --help`). No ROS master needed.
#include <iostream>
#include <string>
#include <vector>

#include "reliability_fusion/io/replay.h"

int main(int argc, char** argv)
{
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return reliability_fusion::replayMain(args, std::cin, std::cout, std::cerr);
}
