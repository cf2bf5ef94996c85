// Person detectors of the camera scorer (issue 4): one interface, several members, each with its
// own monotone score calibration into [0, 1], merged by non-maximum suppression.
// ROS-free: OpenCV only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/objdetect.hpp>

namespace reliability_fusion
{

/// One person hypothesis in image pixels.
struct Detection
{
  cv::Rect2d box;       ///< full-body box estimate
  double score = 0.0;   ///< calibrated person score in [kMinDetectionScore, kMaxDetectionScore]
  double raw = 0.0;     ///< the member's own confidence (SVM margin, neighbours, DNN probability)
  std::string source;   ///< which member found it
};

/// Logistic map of a raw confidence: 1 / (1 + exp(-gain * (raw - offset))). Monotone in raw.
double logisticScore(double raw, double gain, double offset);

/// Limits of a detection's calibrated score: a detection never claims certainty either way. The
/// calibration rests on a few dozen labelled people, which support about (n + 1) / (n + 2) at best.
constexpr double kMinDetectionScore = 0.02;
constexpr double kMaxDetectionScore = 0.98;

/// A member's calibration map: logisticScore(raw, gain, offset) kept within
/// [kMinDetectionScore, kMaxDetectionScore]. gain and offset per member are fitted on labelled
/// images (scripts/measure-real prints the fit and the reliability table).
double calibratedScore(double raw, double gain, double offset);

/// Intersection over union of two boxes (0 when either is empty).
double iou(const cv::Rect2d& a, const cv::Rect2d& b);

class PersonDetector
{
public:
  virtual ~PersonDetector() = default;
  /// Detects people in `image` (BGR, 8-bit) inside `roi` (full image when empty); boxes are in
  /// full-image pixels.
  virtual std::vector<Detection> detect(const cv::Mat& image, const cv::Rect& roi) = 0;
  /// Smallest region (width, height) in which the member can find anything.
  virtual cv::Size minimumSize() const = 0;
  virtual std::string name() const = 0;
  /// True for members meant for close people (large in the image): the region search around a
  /// small (far) tracked person skips them.
  virtual bool forClosePeople() const { return false; }
};

/// HOG + linear SVM (OpenCV's people detectors). Score: logistic of the SVM margin.
struct HogParameters
{
  bool daimler = false;        ///< false: default 64x128 detector; true: Daimler 48x96 (small, far people)
  double hit_threshold = 0.0;  ///< SVM margin floor passed to detectMultiScale (whole frame)
  double region_hit_threshold = -0.3;  ///< the floor inside a search region around the tracked person
  double scale = 1.05;         ///< pyramid step
  int stride = 8;              ///< window stride in pixels
  /// Calibration: logistic of the margin (fitted on the labelled images by scripts/measure-real
  /// --fit: only 10 whole-frame detections, 5 people, so a rough fit).
  double gain = 1.9;           ///< logistic gain on the margin
  double offset = 0.6;         ///< margin at which the score is 0.5
};

class HogDetector : public PersonDetector
{
public:
  explicit HogDetector(const HogParameters& parameters);
  std::vector<Detection> detect(const cv::Mat& image, const cv::Rect& roi) override;
  cv::Size minimumSize() const override;
  std::string name() const override { return parameters_.daimler ? "hog_daimler" : "hog"; }

private:
  HogParameters parameters_;
  cv::HOGDescriptor hog_;
};

/// Haar cascade for close, truncated people: the upper body (head and shoulders) or, for a person
/// facing the robot, the frontal face. The box is extended to a full-body estimate (the body box
/// is body_width_ratio x the cascade box wide, centred on it, and body_height_ratio x its height
/// tall from its top). Score: logistic of the neighbour count.
struct CascadeParameters
{
  std::string name = "upperbody";
  std::string file = "/usr/share/opencv4/haarcascades/haarcascade_upperbody.xml";
  double body_width_ratio = 0.75;
  double scale = 1.1;
  int min_neighbors = 2;
  int min_size = 40;             ///< smallest cascade box in pixels (in the detector's image)
  double max_size_ratio = 1.0;   ///< largest cascade box, as a fraction of the image height
  double detect_scale = 0.5;     ///< the cascade runs on the image resized by this (close people are large)
  double body_height_ratio = 3.0; ///< full body height / upper-body box height
  double gain = 0.5;              ///< logistic gain on the neighbour count
  double offset = 4.0;            ///< neighbour count at which the score is 0.5
};

class CascadeDetector : public PersonDetector
{
public:
  /// Throws std::invalid_argument when the cascade file cannot be loaded.
  explicit CascadeDetector(const CascadeParameters& parameters);
  std::vector<Detection> detect(const cv::Mat& image, const cv::Rect& roi) override;
  cv::Size minimumSize() const override;
  std::string name() const override { return parameters_.name; }
  bool forClosePeople() const override { return true; }

private:
  CascadeParameters parameters_;
  cv::CascadeClassifier cascade_;
};

/// A user-supplied network through OpenCV DNN (ONNX, Caffe, Darknet, TensorFlow...). Its output
/// rows must be YOLO-like: cx, cy, w, h, objectness, class scores... (Darknet [yolo]/[region]
/// layers give this; coordinates normalised to [0, 1], or in input pixels when any exceeds 1.5).
/// Score: the person column (OpenCV's Darknet [yolo]/[region] layers already multiply it by the
/// objectness; for raw YOLO exports set multiply_objectness). A probability: identity map.
struct DnnParameters
{
  std::string model;              ///< .onnx, .caffemodel, .weights, ...
  std::string config;             ///< .prototxt / .cfg where the format needs one
  int input_width = 416;
  int input_height = 416;
  int person_class = 0;           ///< class index of "person"
  double scale = 1.0 / 255.0;     ///< pixel scale before the network
  cv::Scalar mean = cv::Scalar(0, 0, 0);
  bool swap_rb = true;            ///< BGR image -> RGB network input
  double confidence_floor = 0.25; ///< rows below are dropped
  bool multiply_objectness = false; ///< score = objectness x class column (raw YOLOv5-style outputs)
};

class DnnDetector : public PersonDetector
{
public:
  /// Throws std::invalid_argument when the model cannot be read.
  explicit DnnDetector(const DnnParameters& parameters);
  std::vector<Detection> detect(const cv::Mat& image, const cv::Rect& roi) override;
  cv::Size minimumSize() const override { return { 16, 16 }; }
  std::string name() const override { return "dnn"; }

private:
  DnnParameters parameters_;
  cv::dnn::Net net_;
};

/// Runs members in turn and merges their boxes by non-maximum suppression on the calibrated score.
class EnsembleDetector
{
public:
  explicit EnsembleDetector(double nms_iou = 0.4) : nms_iou_(nms_iou) {}
  void add(std::unique_ptr<PersonDetector> member) { members_.push_back(std::move(member)); }
  std::size_t size() const { return members_.size(); }
  const PersonDetector& member(std::size_t i) const { return *members_.at(i); }
  /// Detections of every member in `roi` (members whose minimum size does not fit are skipped),
  /// clipped to the image and merged by NMS.
  /// With `far_only`, members for close people are skipped.
  std::vector<Detection> detect(const cv::Mat& image, const cv::Rect& roi, bool far_only = false);
  /// Each member's own detections in `roi` (clipped to the image, not merged): for calibration.
  std::vector<Detection> detectEach(const cv::Mat& image, const cv::Rect& roi);

private:
  std::vector<std::unique_ptr<PersonDetector>> members_;
  double nms_iou_;
};

/// Greedy NMS: highest score first; a box overlapping a kept one by more than `iou_threshold`
/// (or lying mostly inside it) is dropped.
std::vector<Detection> nonMaximumSuppression(std::vector<Detection> detections, double iou_threshold);

}  // namespace reliability_fusion
