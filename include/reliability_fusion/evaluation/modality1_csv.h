// Modality 1 of the thesis' experiment read from a score CSV (docs/method.md section 7: a real
// video run through the project's camera scorer). ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "reliability_fusion/simulation/simulated_modality.h"

namespace reliability_fusion
{

/// Reads a score CSV as written by `score_video`: a header naming at least the columns frame,
/// detected and score (any order; others such as x,y,width,height are ignored), then one row per
/// frame. detected is 0 or 1; a row with detected = 0 is a missing frame, as is a frame without a
/// row. Frames are numbered from 0; frames >= `frames` are ignored (counted in `ignored`).
/// Throws std::runtime_error "line N: ..." on a malformed row, a duplicate frame, or a detected
/// row whose score is not a finite number.
Modality1Trace readModality1Csv(std::istream& in, std::size_t stable_from, std::size_t frames = kExperimentFrames,
                                std::size_t* ignored = nullptr);

/// Opens `path` and reads it with readModality1Csv (source = path). std::runtime_error "cannot open
/// 'PATH'" or "PATH: line N: ..." otherwise.
Modality1Trace loadModality1Csv(const std::string& path, std::size_t stable_from, std::size_t* ignored = nullptr);

}  // namespace reliability_fusion
