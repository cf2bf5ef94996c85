#include "reliability_fusion/camera/camera_scorer.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

CameraScorerParameters::CameraScorerParameters()
{
  hog_daimler.daimler = true;
  // Daimler margins run higher than the default detector's and mean less: fitted on the labelled
  // images (scripts/measure-real --fit: 319 whole-frame detections, 18 people)
  hog_daimler.gain = 2.04;
  hog_daimler.offset = 2.49;
  face.name = "face";
  face.file = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
  face.min_size = 20;
  face.min_neighbors = 4;
  face.body_width_ratio = 2.5;
  face.body_height_ratio = 7.5;
  face.offset = 6.0;
  face.max_size_ratio = 0.25;
  upperbody.scale = 1.05;  // upper bodies in odd poses need the finer pyramid; faces do not
}

namespace
{
std::vector<std::string> splitList(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty())
      out.push_back(item);
  }
  return out;
}
}  // namespace

void CameraScorerParameters::validate() const
{
  const auto members = splitList(detectors);
  if (members.empty())
  {
    throw std::invalid_argument(parameterError("detectors", "'" + detectors + "'",
                                               "a comma-separated list of ssd, hog, hog_daimler, upperbody, face, dnn"));
  }
  for (const auto& m : members)
  {
    if (m != "ssd" && m != "hog" && m != "hog_daimler" && m != "upperbody" && m != "face" && m != "dnn")
    {
      throw std::invalid_argument(parameterError("detectors", "'" + detectors + "'",
                                                 "a comma-separated list of ssd, hog, hog_daimler, upperbody, face, dnn"));
    }
  }
  if (max_width != 0 && max_width < 64)
    throw std::invalid_argument(parameterError("max_width", std::to_string(max_width), "0 (no limit) or >= 64 px"));
  if (full_scan_every < 1)
    throw std::invalid_argument(parameterError("full_scan_every", std::to_string(full_scan_every), "an integer >= 1"));
  if (full_scan_nice < 0 || full_scan_nice > 19)
    throw std::invalid_argument(parameterError("full_scan_nice", std::to_string(full_scan_nice), "an integer in [0, 19]"));
  if (!(roi_margin >= 0.0 && roi_margin <= 5.0))
    throw std::invalid_argument(parameterError("roi_margin", roi_margin, "in [0, 5]"));
  if (!(close_height >= 0.0 && close_height <= 1.0))
    throw std::invalid_argument(parameterError("close_height", close_height, "in [0, 1]"));
  if (!(nms_iou > 0.0 && nms_iou <= 1.0))
    throw std::invalid_argument(parameterError("nms_iou", nms_iou, "in (0, 1]"));
  if (tracker.lost_frames < 0)
    throw std::invalid_argument(parameterError("lost_frames", std::to_string(tracker.lost_frames), "an integer >= 0"));
  if (!(tracker.iou_gate > 0.0 && tracker.iou_gate <= 1.0))
    throw std::invalid_argument(parameterError("iou_gate", tracker.iou_gate, "in (0, 1]"));
  if (!(tracker.start_score >= 0.0 && tracker.start_score <= 1.0))
    throw std::invalid_argument(parameterError("start_score", tracker.start_score, "in [0, 1]"));
  for (const HogParameters* h : { &hog, &hog_daimler })
  {
    if (!(h->scale > 1.0 && h->scale <= 2.0))
      throw std::invalid_argument(parameterError("hog_scale", h->scale, "in (1, 2]"));
    if (!(h->gain > 0.0))
      throw std::invalid_argument(parameterError("hog_gain", h->gain, "> 0"));
    if (h->stride < 1 || h->stride > 64)
      throw std::invalid_argument(parameterError("hog_stride", std::to_string(h->stride), "in [1, 64]"));
  }
  for (const HogParameters* h : { &hog, &hog_daimler })
  {
    if (!std::isfinite(h->offset))
      throw std::invalid_argument(parameterError("hog_offset", h->offset, "a finite number"));
    if (!std::isfinite(h->hit_threshold) || !std::isfinite(h->region_hit_threshold))
      throw std::invalid_argument(parameterError("hog_hit_threshold", h->hit_threshold, "a finite number"));
  }
  for (const CascadeParameters* c : { &upperbody, &face })
  {
    if (!(c->gain > 0.0) || !std::isfinite(c->gain))
      throw std::invalid_argument(parameterError(c->name + "_gain", c->gain, "finite and > 0"));
    if (!std::isfinite(c->offset))
      throw std::invalid_argument(parameterError(c->name + "_offset", c->offset, "a finite number"));
    if (!(c->scale > 1.0 && c->scale <= 2.0))
      throw std::invalid_argument(parameterError(c->name + "_scale", c->scale, "in (1, 2]"));
    if (c->min_size < 4 || c->min_neighbors < 0)
      throw std::invalid_argument(parameterError(c->name + "_min_size", std::to_string(c->min_size), "an integer >= 4"));
    if (!(c->detect_scale > 0.0 && c->detect_scale <= 1.0) || !(c->body_height_ratio > 0.0) ||
        !(c->body_width_ratio > 0.0) || !(c->max_size_ratio > 0.0))
      throw std::invalid_argument(parameterError(c->name + "_detect_scale", c->detect_scale, "in (0, 1] (and box ratios > 0)"));
  }
  if (dnn.person_class < 0)
    throw std::invalid_argument(parameterError("dnn_class", std::to_string(dnn.person_class), "an integer >= 0"));
  if (!(dnn.scale > 0.0) || !std::isfinite(dnn.scale))
    throw std::invalid_argument(parameterError("dnn_scale", dnn.scale, "finite and > 0"));
  if (dnn.input_width < 1 || dnn.input_height < 1)
    throw std::invalid_argument(parameterError("dnn_width", std::to_string(dnn.input_width) + "x" +
                                               std::to_string(dnn.input_height), "integers >= 1 (dnn_width, dnn_height)"));
  if (!(dnn.confidence_floor >= 0.0 && dnn.confidence_floor <= 1.0))
    throw std::invalid_argument(parameterError("dnn_confidence_floor", dnn.confidence_floor, "in [0, 1]"));
  ssd.validate();
}

namespace
{
void addMembers(EnsembleDetector& ensemble, const CameraScorerParameters& p)
{
  for (const auto& m : splitList(p.detectors))
  {
    if (m == "ssd")
      ensemble.add(std::make_unique<SsdDetector>(p.ssd));
    else if (m == "hog")
      ensemble.add(std::make_unique<HogDetector>(p.hog));
    else if (m == "hog_daimler")
    {
      HogParameters d = p.hog_daimler;
      d.daimler = true;
      ensemble.add(std::make_unique<HogDetector>(d));
    }
    else if (m == "upperbody")
      ensemble.add(std::make_unique<CascadeDetector>(p.upperbody));
    else if (m == "face")
      ensemble.add(std::make_unique<CascadeDetector>(p.face));
    else if (m == "dnn")
      ensemble.add(std::make_unique<DnnDetector>(p.dnn));
  }
}

cv::Rect2d scaled(const cv::Rect2d& r, double k)
{
  return { r.x * k, r.y * k, r.width * k, r.height * k };
}

cv::Point2d centre(const cv::Rect2d& r)
{
  return { r.x + r.width / 2.0, r.y + r.height / 2.0 };
}
}  // namespace

CameraScorer::CameraScorer(const CameraScorerParameters& parameters)
  : parameters_(parameters), ensemble_(parameters.nms_iou), tracker_(parameters.tracker)
{
  parameters_.validate();
  addMembers(ensemble_, parameters_);
  for (std::size_t i = 0; i < ensemble_.size(); ++i)
  {
    const cv::Size s = ensemble_.member(i).minimumSize();
    min_size_.width = std::max(min_size_.width, s.width);
    min_size_.height = std::max(min_size_.height, s.height);
  }
  if (parameters_.full_scan_thread)
  {
    // The per-frame path's first region search allocates the networks' buffers (~0.3 s for the
    // SSD): done here, not on the first tracked frame.
    const cv::Mat blank(std::max(240, 2 * min_size_.height), std::max(320, 2 * min_size_.width), CV_8UC3,
                        cv::Scalar::all(0));
    ensemble_.detect(blank, cv::Rect(0, 0, blank.cols / 2, blank.rows / 2));
    // The worker's own members (a network or a cascade is never shared between threads), made on
    // the worker at its first scan: their loading is off the per-frame path and the constructor.
    worker_ = std::make_unique<FullScanWorker>(
        [p = parameters_, members = std::shared_ptr<EnsembleDetector>()](const cv::Mat& frame) mutable {
          if (!members)
          {
            members = std::make_shared<EnsembleDetector>(p.nms_iou);
            addMembers(*members, p);
          }
          return members->detect(frame, cv::Rect());
        },
        parameters_.full_scan_nice);
  }
}

CameraScorer::~CameraScorer() = default;  // the worker finishes a scan in progress, then joins

void CameraScorer::reset()
{
  tracker_.reset();
  since_full_scan_ = 0;
  ++generation_;  // a scan in flight belongs to the old sequence
}

void CameraScorer::waitForFullScan()
{
  if (worker_)
    worker_->waitForResult();
}

double CameraScorer::detectionScale(const cv::Mat& image) const
{
  return parameters_.max_width > 0 && image.cols > parameters_.max_width ? double(parameters_.max_width) / image.cols
                                                                           : 1.0;
}

cv::Mat CameraScorer::downscale(const cv::Mat& image, double scale) const
{
  if (image.depth() != CV_8U)
    throw std::invalid_argument("frame of depth " + std::to_string(image.depth()) + ": 8-bit frames only");
  const int w = cvRound(image.cols * scale), h = cvRound(image.rows * scale);  // as cv::resize rounds
  if (w < kMinFrameSide || h < kMinFrameSide)
  {
    throw std::invalid_argument("degenerate frame " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                                ": " + std::to_string(w) + "x" + std::to_string(h) + " px after the max_width " +
                                "downscale, at least " + std::to_string(kMinFrameSide) + " px a side needed");
  }
  if (scale >= 1.0)
    return image;
  cv::Mat small;
  cv::resize(image, small, cv::Size(), scale, scale, cv::INTER_AREA);
  return small;
}

std::vector<Detection> CameraScorer::fullFrameDetections(const cv::Mat& image)
{
  if (image.empty())
    return {};
  const double scale = detectionScale(image);
  std::vector<Detection> d = ensemble_.detect(downscale(image, scale), cv::Rect());
  for (auto& x : d)
    x.box = scaled(x.box, 1.0 / scale);
  return d;
}

std::vector<Detection> CameraScorer::memberDetections(const cv::Mat& image)
{
  if (image.empty())
    return {};
  const double scale = detectionScale(image);
  std::vector<Detection> d = ensemble_.detectEach(downscale(image, scale), cv::Rect());
  for (auto& x : d)
    x.box = scaled(x.box, 1.0 / scale);
  return d;
}

std::vector<Detection> CameraScorer::regionDetections(const cv::Mat& small, const cv::Rect2d& p, bool* left_frame)
{
  // The search region: the predicted box grown by roi_margin on each side, at least what the
  // members need.
  double w = p.width * (1.0 + 2.0 * parameters_.roi_margin);
  double h = p.height * (1.0 + 2.0 * parameters_.roi_margin);
  w = std::max(w, 1.25 * min_size_.width);
  h = std::max(h, 1.25 * min_size_.height);
  const cv::Point2d c(p.x + p.width / 2.0, p.y + p.height / 2.0);
  const cv::Rect full(0, 0, small.cols, small.rows);
  const cv::Rect roi = cv::Rect(cvFloor(c.x - w / 2), cvFloor(c.y - h / 2), cvCeil(w), cvCeil(h)) & full;
  *left_frame = roi.area() == 0;
  if (*left_frame)
    return {};
  // A miss in the region: the tracker coasts on its prediction; the whole frame is scanned at the
  // next periodic scan, or as soon as the track is lost.
  return ensemble_.detect(small, roi, p.height < parameters_.close_height * small.rows);
}

std::vector<Detection> CameraScorer::searchSynchronously(const cv::Mat& small, CameraScore& result)
{
  const auto prediction = tracker_.predicted();
  bool full_scan = !prediction || since_full_scan_ + 1 >= parameters_.full_scan_every;
  std::vector<Detection> detections;
  if (!full_scan)
  {
    bool left_frame = false;
    detections = regionDetections(small, *prediction, &left_frame);
    full_scan = left_frame;  // the prediction has left the frame
  }
  if (full_scan)
  {
    detections = ensemble_.detect(small, cv::Rect());  // = fullFrameDetections at the detection scale
    since_full_scan_ = 0;
    ++full_scans_;
  }
  else
  {
    ++since_full_scan_;
  }
  result.full_scan = full_scan;
  return detections;
}

void CameraScorer::mergeScan(const FullScanResult& scan, const cv::Size& size, const std::optional<cv::Point2d>& target,
                             CameraScore& result)
{
  if (scan.job.generation != generation_ || scan.frame_size != size)
    return;  // scanned before a reset, or a frame of another size
  last_scan_ms_ = scan.milliseconds;
  if (!scan.error.empty())
  {
    ++scan_errors_;
    last_scan_error_ = scan.error;
    return;
  }
  // The scan saw the frame of scan_lag frames ago: its boxes move with the track since then.
  cv::Point2d motion(0.0, 0.0);
  if (scan.job.track_id != 0 && tracker_.trackId() == scan.job.track_id)
    motion = centre(tracker_.box()) - scan.job.track_centre;
  tracker_.merge(scan.detections, motion, target, size);
  ++full_scans_;
  result.full_scan = true;
  result.scan_lag = static_cast<int>(frames_ - scan.job.frame_index);
  merged_ = scan.detections;
  for (auto& d : merged_)
  {
    d.box.x += motion.x;
    d.box.y += motion.y;
  }
}

std::vector<Detection> CameraScorer::searchAsynchronously(const cv::Mat& small, const std::optional<cv::Point2d>& target,
                                                          CameraScore& result, bool* scan_due)
{
  merged_.clear();
  if (auto scan = worker_->take())
    mergeScan(*scan, small.size(), target, result);
  // Every frame: the region search around the track's prediction (a new track's box when a scan
  // has just started it). Without a track the frame carries the newest scan's verdict: nobody.
  const auto prediction = tracker_.predicted();
  std::vector<Detection> detections;
  // due: no track, the periodic scan, or a coasting track (the region search lost it: the scan
  // costs the per-frame path nothing, and its merge re-anchors the track)
  *scan_due = !prediction || since_full_scan_ + 1 >= parameters_.full_scan_every || tracker_.missed() > 0;
  if (prediction)
  {
    bool left_frame = false;
    detections = regionDetections(small, *prediction, &left_frame);
    *scan_due = *scan_due || left_frame;
  }
  result.scored = prediction.has_value() || full_scans_ > 0;
  return detections;
}

void CameraScorer::submitScan(const cv::Mat& small, bool owned)
{
  FullScanJob job;
  job.frame_index = frames_;
  job.generation = generation_;
  job.track_id = tracker_.trackId();
  job.track_centre = centre(tracker_.box());
  if (!worker_->idle())
  {
    ++since_full_scan_;  // due, but the worker is busy: the next frame asks again
    return;
  }
  // the caller's buffer (a ROS message's) is not the worker's to keep; a downscaled copy is ours
  job.frame = owned ? small : small.clone();
  worker_->submit(std::move(job));
  since_full_scan_ = 0;
}

CameraScore CameraScorer::process(const cv::Mat& image, const std::optional<cv::Point2d>& target)
{
  CameraScore result;
  ++frames_;
  if (image.empty())
  {
    return result;
  }
  const double scale = detectionScale(image);
  const cv::Mat small = downscale(image, scale);
  std::optional<cv::Point2d> small_target;
  if (target)
    small_target = cv::Point2d(target->x * scale, target->y * scale);

  bool scan_due = false;
  std::vector<Detection> detections = worker_ ? searchAsynchronously(small, small_target, result, &scan_due)
                                              : searchSynchronously(small, result);
  const CameraTrackUpdate u = tracker_.update(detections, small_target, small.size());
  if (worker_)
  {
    if (scan_due)
      submitScan(small, scale < 1.0);  // after the update: the job remembers the track's box in this frame
    else
      ++since_full_scan_;
    detections.insert(detections.end(), merged_.begin(), merged_.end());
  }
  const double inv = 1.0 / scale;
  result.detected = u.detected;
  result.score = u.detected ? u.score : 0.0;
  result.track_id = u.track_id;
  // the tracked box stays inside the image, also while coasting
  result.box = scaled(u.box & cv::Rect2d(0, 0, small.cols, small.rows), inv);
  for (auto& d : detections)
  {
    d.box = scaled(d.box, inv);
    result.detections.push_back(d);
  }
  return result;
}

}  // namespace reliability_fusion
