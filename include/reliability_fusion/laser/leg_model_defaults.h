// Written by scripts/calibrate-laser from the leg_tracker recordings (BSD-3): positives 1,2,3,6, negative_2 /left_scan /right_scan (the same numbers as config/laser_model.yaml).
#pragma once

namespace reliability_fusion
{
namespace leg_model_defaults
{
constexpr float kLegWeights[] = { -0.978754f, -3.53692f, -0.363366f, -2.62814f, -0.862117f, 10.0725f, 5.15865f, -0.474992f, -0.210705f, 4.51955f, -0.0977158f, 1.64327f, -21.2241f, -0.684841f };
constexpr float kPairWeights[] = { 1.10793f, 1.61361f, -0.194943f, -2.70987f, -2.97723f };
constexpr float kSingleWeights[] = { -0.579163f, 1.00052f };
constexpr float kTrackWeights[] = { -3.91069f, 1.03735f, 4.24557f, 2.76881f };
}  // namespace leg_model_defaults
}  // namespace reliability_fusion
