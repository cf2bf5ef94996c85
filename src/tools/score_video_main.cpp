// score_video: the camera scorer on a video or images, one CSV row per frame (see --help).
#include <iostream>
#include <string>
#include <vector>

#include "reliability_fusion/camera/score_video.h"

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  return reliability_fusion::scoreVideoMain(args, std::cout, std::cerr);
}
