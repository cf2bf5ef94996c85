// The `score_video` tool: the camera scorer on a video or a list of images, one CSV row per frame.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "reliability_fusion/camera/camera_scorer.h"

namespace reliability_fusion
{

struct ScoreVideoOptions
{
  CameraScorerParameters scorer;
  std::vector<std::string> inputs;  ///< one video file, or image files in order
  long max_frames = -1;             ///< -1: all
  std::string detections;           ///< optional CSV of every merged detection
  std::string members;              ///< optional CSV of each member's own whole-frame detections
  bool each = false;                ///< a fresh tracker per image (independent snapshots)
  bool help = false;
};

/// Parses the options (the camera scorer nodelet's parameters, as --name VALUE). Throws
/// std::invalid_argument with a one-line message.
ScoreVideoOptions parseScoreVideoArguments(const std::vector<std::string>& args);
std::string scoreVideoUsage();
/// Returns the exit status: 0 ok; 2 (and one line "score_video: ..." naming the file on `err`) for
/// a bad option or any unusable input. Never throws.
int scoreVideoMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace reliability_fusion
