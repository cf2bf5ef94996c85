#include "reliability_fusion/camera/person_detector.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace reliability_fusion
{

double logisticScore(double raw, double gain, double offset)
{
  return 1.0 / (1.0 + std::exp(-gain * (raw - offset)));
}

double calibratedScore(double raw, double gain, double offset)
{
  return std::min(kMaxDetectionScore, std::max(kMinDetectionScore, logisticScore(raw, gain, offset)));
}

double iou(const cv::Rect2d& a, const cv::Rect2d& b)
{
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

namespace
{
cv::Rect clipRoi(const cv::Rect& roi, const cv::Size& size)
{
  const cv::Rect full(0, 0, size.width, size.height);
  return roi.area() > 0 ? (roi & full) : full;
}
}  // namespace

// ---- HOG -------------------------------------------------------------------------------------
HogDetector::HogDetector(const HogParameters& parameters) : parameters_(parameters)
{
  if (parameters_.daimler)
  {
    hog_ = cv::HOGDescriptor(cv::Size(48, 96), cv::Size(16, 16), cv::Size(8, 8), cv::Size(8, 8), 9);
    hog_.setSVMDetector(cv::HOGDescriptor::getDaimlerPeopleDetector());
  }
  else
  {
    hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  }
}

cv::Size HogDetector::minimumSize() const
{
  return hog_.winSize;
}

std::vector<Detection> HogDetector::detect(const cv::Mat& image, const cv::Rect& roi_in)
{
  const cv::Rect roi = clipRoi(roi_in, image.size());
  std::vector<Detection> out;
  if (roi.width < hog_.winSize.width || roi.height < hog_.winSize.height)
  {
    return out;
  }
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  // Around the tracked person the prior is strong: accept weaker windows there.
  const bool region = roi.area() < image.rows * image.cols;
  hog_.detectMultiScale(image(roi), found, weights, region ? parameters_.region_hit_threshold : parameters_.hit_threshold,
                        cv::Size(parameters_.stride, parameters_.stride), cv::Size(0, 0), parameters_.scale, 2.0);
  for (std::size_t i = 0; i < found.size(); ++i)
  {
    // The detection window has a margin around the person (OpenCV's sample shrinks it so).
    cv::Rect2d r(found[i]);
    r.x += r.width * 0.1 + roi.x;
    r.width *= 0.8;
    r.y += r.height * 0.07 + roi.y;
    r.height *= 0.8;
    const double margin = i < weights.size() ? weights[i] : 0.0;
    out.push_back({ r, calibratedScore(margin, parameters_.gain, parameters_.offset), margin, name() });
  }
  return out;
}

// ---- Cascade ---------------------------------------------------------------------------------
CascadeDetector::CascadeDetector(const CascadeParameters& parameters) : parameters_(parameters)
{
  if (!cascade_.load(parameters_.file))
  {
    throw std::invalid_argument("cascade_file = '" + parameters_.file +
                                "' cannot be loaded: cascade_file must name an OpenCV cascade XML (Debian's "
                                "opencv-data ships haarcascade_upperbody.xml)");
  }
}

cv::Size CascadeDetector::minimumSize() const
{
  const int s = static_cast<int>(std::ceil(parameters_.min_size / std::min(1.0, std::max(parameters_.detect_scale, 1e-3))));
  return { s, s };
}

std::vector<Detection> CascadeDetector::detect(const cv::Mat& image, const cv::Rect& roi_in)
{
  const cv::Rect roi = clipRoi(roi_in, image.size());
  std::vector<Detection> out;
  if (roi.width * parameters_.detect_scale < parameters_.min_size ||
      roi.height * parameters_.detect_scale < parameters_.min_size)
  {
    return out;
  }
  cv::Mat gray;
  if (image.channels() == 1)
    gray = image(roi).clone();
  else
    cv::cvtColor(image(roi), gray, cv::COLOR_BGR2GRAY);
  const double k = parameters_.detect_scale > 0.0 && parameters_.detect_scale < 1.0 ? parameters_.detect_scale : 1.0;
  if (k < 1.0)
  {
    cv::resize(gray, gray, cv::Size(), k, k, cv::INTER_AREA);
  }
  cv::equalizeHist(gray, gray);
  std::vector<cv::Rect> found;
  std::vector<int> neighbours;
  const int max_size = std::max(parameters_.min_size,
                                static_cast<int>(parameters_.max_size_ratio * image.rows * k));
  cascade_.detectMultiScale(gray, found, neighbours, parameters_.scale, parameters_.min_neighbors, 0,
                            cv::Size(parameters_.min_size, parameters_.min_size), cv::Size(max_size, max_size));
  for (std::size_t i = 0; i < found.size(); ++i)
  {
    // Upper body (head and shoulders) -> full body: same centre line, narrower, taller.
    const cv::Rect2d u(found[i].x / k, found[i].y / k, found[i].width / k, found[i].height / k);
    cv::Rect2d r;
    r.width = u.width * parameters_.body_width_ratio;
    r.x = roi.x + u.x + (u.width - r.width) / 2.0;
    r.y = roi.y + u.y;
    r.height = u.height * parameters_.body_height_ratio;
    const double n = i < neighbours.size() ? neighbours[i] : parameters_.min_neighbors;
    out.push_back({ r, calibratedScore(n, parameters_.gain, parameters_.offset), n, name() });
  }
  return out;
}

// ---- DNN -------------------------------------------------------------------------------------
DnnDetector::DnnDetector(const DnnParameters& parameters) : parameters_(parameters)
{
  if (parameters_.model.empty() || !std::ifstream(parameters_.model).good())
  {
    throw std::invalid_argument("dnn_model = '" + parameters_.model +
                                "' cannot be read: dnn_model must name a network file (ONNX, Caffe, Darknet...)");
  }
  try
  {
    net_ = cv::dnn::readNet(parameters_.model, parameters_.config);
  }
  catch (const cv::Exception& e)
  {
    throw std::invalid_argument("dnn_model = '" + parameters_.model + "' (dnn_config = '" + parameters_.config +
                                "') cannot be loaded by OpenCV DNN: " + e.what());
  }
  if (net_.empty())
  {
    throw std::invalid_argument("dnn_model = '" + parameters_.model + "' gave an empty network");
  }
  if (parameters_.input_width < 1 || parameters_.input_height < 1)
  {
    throw std::invalid_argument("dnn_width = " + std::to_string(parameters_.input_width) + ", dnn_height = " +
                                std::to_string(parameters_.input_height) + " are out of range: both must be >= 1");
  }
}

std::vector<Detection> DnnDetector::detect(const cv::Mat& image, const cv::Rect& roi_in)
{
  const cv::Rect roi = clipRoi(roi_in, image.size());
  std::vector<Detection> out;
  if (roi.area() == 0)
  {
    return out;
  }
  const cv::Mat blob =
      cv::dnn::blobFromImage(image(roi), parameters_.scale, cv::Size(parameters_.input_width, parameters_.input_height),
                             parameters_.mean, parameters_.swap_rb, false);
  net_.setInput(blob);
  std::vector<cv::Mat> outputs;
  net_.forward(outputs, net_.getUnconnectedOutLayersNames());
  for (cv::Mat o : outputs)
  {
    if (o.dims > 2)
    {
      o = o.reshape(1, static_cast<int>(o.total() / static_cast<std::size_t>(o.size[o.dims - 1])));
    }
    const int cls_col = 5 + parameters_.person_class;
    if (o.cols <= cls_col)
    {
      continue;
    }
    for (int r = 0; r < o.rows; ++r)
    {
      const float* row = o.ptr<float>(r);
      const double p = static_cast<double>(row[cls_col]) *
                       (parameters_.multiply_objectness ? static_cast<double>(row[4]) : 1.0);
      if (!(p >= parameters_.confidence_floor))
      {
        continue;
      }
      double cx = row[0], cy = row[1], w = row[2], h = row[3];
      const bool pixels = cx > 1.5 || cy > 1.5 || w > 1.5 || h > 1.5;
      const double sx = pixels ? static_cast<double>(roi.width) / parameters_.input_width : roi.width;
      const double sy = pixels ? static_cast<double>(roi.height) / parameters_.input_height : roi.height;
      cv::Rect2d box((cx - w / 2) * sx + roi.x, (cy - h / 2) * sy + roi.y, w * sx, h * sy);
      out.push_back({ box, std::min(kMaxDetectionScore, std::max(kMinDetectionScore, p)), p, name() });
    }
  }
  return nonMaximumSuppression(out, 0.45);
}

// ---- Ensemble ----------------------------------------------------------------------------------
std::vector<Detection> nonMaximumSuppression(std::vector<Detection> detections, double iou_threshold)
{
  // NaN scores never reach here (members produce finite scores from finite parameters); drop any.
  detections.erase(std::remove_if(detections.begin(), detections.end(),
                                  [](const Detection& d) { return !std::isfinite(d.score) || d.box.area() <= 0; }),
                   detections.end());
  // Highest score first; equal scores (the calibration's limits) by the member's own confidence.
  std::stable_sort(detections.begin(), detections.end(), [](const Detection& a, const Detection& b) {
    return a.score > b.score || (a.score == b.score && a.source == b.source && a.raw > b.raw);
  });
  std::vector<Detection> kept;
  for (const auto& d : detections)
  {
    bool suppressed = false;
    for (const auto& k : kept)
    {
      const double inter = (d.box & k.box).area();
      if (iou(d.box, k.box) > iou_threshold || (d.box.area() > 0 && inter / d.box.area() > 0.8))
      {
        suppressed = true;
        break;
      }
    }
    if (!suppressed)
    {
      kept.push_back(d);
    }
  }
  return kept;
}

namespace
{
/// Boxes never run past the image (an extended body estimate keeps its visible part).
void clipToImage(std::vector<Detection>& detections, const cv::Size& size)
{
  const cv::Rect2d image(0, 0, size.width, size.height);
  for (auto& d : detections)
    d.box &= image;
}
}  // namespace

std::vector<Detection> EnsembleDetector::detect(const cv::Mat& image, const cv::Rect& roi, bool far_only)
{
  std::vector<Detection> all;
  for (auto& m : members_)
  {
    if (far_only && m->forClosePeople())
      continue;
    std::vector<Detection> d = m->detect(image, roi);
    all.insert(all.end(), d.begin(), d.end());
  }
  clipToImage(all, image.size());
  return nonMaximumSuppression(std::move(all), nms_iou_);
}

std::vector<Detection> EnsembleDetector::detectEach(const cv::Mat& image, const cv::Rect& roi)
{
  std::vector<Detection> all;
  for (auto& m : members_)
  {
    std::vector<Detection> d = m->detect(image, roi);
    all.insert(all.end(), d.begin(), d.end());
  }
  clipToImage(all, image.size());
  return all;
}

}  // namespace reliability_fusion
