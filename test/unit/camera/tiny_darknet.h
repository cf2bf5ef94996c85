// Writes a tiny Darknet person detector that the tests can load with OpenCV DNN: one 1x1
// convolution with stride 8 (a 4x4 grid on a 32x32 input) and a [yolo] layer with one anchor
// and one class. Its weights are chosen so that the outputs are known in closed form:
//   objectness = sigmoid(obj_bias + obj_red_weight * (red channel of the input / 255, averaged
//   over the cell's sampled pixel)), class score = sigmoid(class_bias), x/y offsets 0.5, box =
//   the anchor (8 x 16 input pixels = 0.25 x 0.5 of the input).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace tiny_darknet
{

inline void write(const std::string& cfg_path, const std::string& weights_path, float obj_bias, float obj_red_weight,
                  float class_bias)
{
  std::ofstream cfg(cfg_path);
  cfg << "[net]\nwidth=32\nheight=32\nchannels=3\n\n"
         "[convolutional]\nfilters=6\nsize=1\nstride=8\npad=0\nactivation=linear\n\n"
         "[yolo]\nmask=0\nanchors=8,16\nclasses=1\nnum=1\n";
  std::ofstream w(weights_path, std::ios::binary);
  const int32_t version[3] = { 0, 2, 0 };
  const uint64_t seen = 0;
  w.write(reinterpret_cast<const char*>(version), sizeof(version));
  w.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  // biases of the 6 filters: x, y, w, h, objectness, class
  const float biases[6] = { 0.f, 0.f, 0.f, 0.f, obj_bias, class_bias };
  w.write(reinterpret_cast<const char*>(biases), sizeof(biases));
  // weights [filter][channel] (1x1 kernels); the network input is RGB (swapRB from BGR)
  std::vector<float> weights(6 * 3, 0.f);
  weights[4 * 3 + 0] = obj_red_weight;  // objectness <- R
  w.write(reinterpret_cast<const char*>(weights.data()), static_cast<std::streamsize>(weights.size() * sizeof(float)));
}

}  // namespace tiny_darknet
