#include "reliability_fusion/ros/camera_scorer_ros.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <sensor_msgs/image_encodings.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{

CameraScorerRos::CameraScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : common_(nh, pnh, name, { "image", "images" }), pnh_(pnh)
{
  common_.input.modality = "camera";
}

CameraScorerRos::~CameraScorerRos()
{
  // Stop every source of callbacks before the members they use go away.
  common_.stop();
  info_sub_.shutdown();
  target_sub_.shutdown();
  score_pub_.shutdown();
  debug_pub_.shutdown();
}

void CameraScorerRos::readParameters()
{
  CameraScorerParameters& p = parameters_;
  readScorerInputParameters(pnh_, common_.input, false);
  readParameter(pnh_, "detectors", p.detectors, "a comma-separated list of ssd, hog, hog_daimler, upperbody, face, dnn");
  readParameter(pnh_, "max_width", p.max_width, "an integer: 0 or >= 64");
  readParameter(pnh_, "full_scan_every", p.full_scan_every, "an integer >= 1");
  p.full_scan_thread = true;  // the nodelet's default: the image callback never waits for a whole-frame pass
  readParameter(pnh_, "full_scan_thread", p.full_scan_thread, "true or false");
  readParameter(pnh_, "full_scan_nice", p.full_scan_nice, "an integer in [0, 19]");
  readParameter(pnh_, "opencv_threads", opencv_threads_, "an integer in [0, 64]");
  if (opencv_threads_ < 0 || opencv_threads_ > 64)
    throw std::invalid_argument(parameterError("~opencv_threads", std::to_string(opencv_threads_), "an integer in [0, 64]"));
  readParameter(pnh_, "roi_margin", p.roi_margin, "a number in [0, 5]");
  readParameter(pnh_, "close_height", p.close_height, "a number in [0, 1]");
  readParameter(pnh_, "nms_iou", p.nms_iou, "a number in (0, 1]");
  readParameter(pnh_, "lost_frames", p.tracker.lost_frames, "an integer >= 0");
  readParameter(pnh_, "iou_gate", p.tracker.iou_gate, "a number in (0, 1]");
  readParameter(pnh_, "start_score", p.tracker.start_score, "a number in [0, 1]");
  readParameter(pnh_, "hog_gain", p.hog.gain, "a number > 0");
  readParameter(pnh_, "hog_offset", p.hog.offset, "a number");
  readParameter(pnh_, "upperbody_gain", p.upperbody.gain, "a number > 0");
  readParameter(pnh_, "upperbody_offset", p.upperbody.offset, "a number");
  readParameter(pnh_, "face_gain", p.face.gain, "a number > 0");
  readParameter(pnh_, "face_offset", p.face.offset, "a number");
  readParameter(pnh_, "upperbody_file", p.upperbody.file, "a path");
  readParameter(pnh_, "face_file", p.face.file, "a path");
  readParameter(pnh_, "dnn_model", p.dnn.model, "a path");
  readParameter(pnh_, "dnn_config", p.dnn.config, "a path");
  readParameter(pnh_, "dnn_width", p.dnn.input_width, "an integer >= 1");
  readParameter(pnh_, "dnn_height", p.dnn.input_height, "an integer >= 1");
  readParameter(pnh_, "dnn_class", p.dnn.person_class, "an integer >= 0");
  readParameter(pnh_, "dnn_scale", p.dnn.scale, "a number");
  readParameter(pnh_, "dnn_floor", p.dnn.confidence_floor, "a number in [0, 1]");
  readParameter(pnh_, "dnn_swap_rb", p.dnn.swap_rb, "true or false");
  readParameter(pnh_, "dnn_multiply_objectness", p.dnn.multiply_objectness, "true or false");
  readParameter(pnh_, "hog_daimler_gain", p.hog_daimler.gain, "a number > 0");
  readParameter(pnh_, "hog_daimler_offset", p.hog_daimler.offset, "a number");
  readParameter(pnh_, "ssd_model", p.ssd.model, "a path");
  readParameter(pnh_, "ssd_config", p.ssd.config, "a path");
  readParameter(pnh_, "ssd_width", p.ssd.input_width, "an integer in [32, 2048]");
  readParameter(pnh_, "ssd_height", p.ssd.input_height, "an integer in [32, 2048]");
  readParameter(pnh_, "ssd_keep_aspect", p.ssd.keep_aspect, "true or false");
  readParameter(pnh_, "ssd_tiles", p.ssd.tiles, "true or false");
  readParameter(pnh_, "ssd_region_size", p.ssd.region_size, "an integer in [32, 2048]");
  readParameter(pnh_, "ssd_floor", p.ssd.confidence_floor, "a number in [0, 1)");
  readParameter(pnh_, "ssd_nms_iou", p.ssd.nms_iou, "a number in (0, 1]");
  readParameter(pnh_, "ssd_class", p.ssd.person_class, "an integer >= 0");
  readParameter(pnh_, "ssd_gain", p.ssd.gain, "a number > 0");
  readParameter(pnh_, "ssd_offset", p.ssd.offset, "a number");
  readParameter(pnh_, "target_timeout", target_timeout_, "a number > 0");
  if (!(target_timeout_ > 0.0))
    throw std::invalid_argument(parameterError("~target_timeout", target_timeout_, "> 0 s"));
}

void CameraScorerRos::initialize()
{
  readParameters();
  const CameraScorerParameters& p = parameters_;
  if (opencv_threads_ > 0)
    cv::setNumThreads(opencv_threads_);  // process-wide: one core per OpenCV call, the worker on the other
  try
  {
    scorer_ = std::make_unique<CameraScorer>(p);  // validates
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("~") + e.what());
  }

  common_.start("camera scorer", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
  ros::NodeHandle nh = common_.nh();
  it_ = std::make_unique<image_transport::ImageTransport>(nh);
  common_.setInput([this] { return score_pub_.getNumSubscribers() > 0 || debug_pub_.getNumSubscribers() > 0; },
                   [this] {
                     image_transport::TransportHints hints("raw", ros::TransportHints(), pnh_);
                     image_sub_ = it_->subscribe("image", static_cast<uint32_t>(common_.input.queue_size),
                                                 &CameraScorerRos::imageCallback, this, hints);
                   },
                   [this] { image_sub_.shutdown(); });
  auto lock = common_.lockInput();
  auto connect_image = [this](const image_transport::SingleSubscriberPublisher&) { common_.updateInput(); };
  score_pub_ = common_.advertise<ModalityScore>("score", 10);
  debug_pub_ = it_->advertise("debug_image", 1, connect_image, connect_image);
  info_sub_ = nh.subscribe<sensor_msgs::CameraInfo>("camera_info", 1,
                                                    [this](const sensor_msgs::CameraInfoConstPtr& m) { infoCallback(m); });
  target_sub_ = nh.subscribe<geometry_msgs::PointStamped>(
      "target", 1, [this](const geometry_msgs::PointStamped::ConstPtr& m) { targetCallback(m); });
  ROS_INFO("%s: camera scorer (%s, whole-frame pass %s) on %s -> %s", common_.name().c_str(), p.detectors.c_str(),
           p.full_scan_thread ? "on its own thread" : "in the image callback", nh.resolveName("image").c_str(),
           score_pub_.getTopic().c_str());
}

void CameraScorerRos::infoCallback(const sensor_msgs::CameraInfoConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  have_camera_info_ = camera_model_.fromCameraInfo(msg) && msg->K[0] > 0.0;
}

void CameraScorerRos::targetCallback(const geometry_msgs::PointStamped::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(msg->point.x) || !std::isfinite(msg->point.y) || !std::isfinite(msg->point.z))
  {
    ++bad_targets_;
    common_.warn("target", "ignored a non-finite target");
    return;
  }
  target_ = msg;
}

sensor_msgs::ImageConstPtr CameraScorerRos::lastImage() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return last_image_;
}

std::optional<cv::Point2d> CameraScorerRos::projectTarget(const std_msgs::Header& header, const cv::Size& size)
{
  if (!target_ || !have_camera_info_)
    return std::nullopt;
  if (std::fabs(header.stamp.toSec() - target_->header.stamp.toSec()) > target_timeout_)
    return std::nullopt;
  geometry_msgs::PointStamped in = *target_, out;
  try
  {
    if (in.header.frame_id == header.frame_id)
      out = in;
    else
    {
      in.header.stamp = ros::Time(0);
      common_.tf().transform(in, out, header.frame_id);
    }
  }
  catch (const tf2::TransformException& e)
  {
    ++common_.tf_failures;
    common_.warn("transform", "cannot bring the target from " + target_->header.frame_id + " into " + header.frame_id + ": " +
                 e.what());
    return std::nullopt;
  }
  if (!(out.point.z > 0.0))
    return std::nullopt;  // behind the camera (or not finite)
  cv::Point2d px = camera_model_.project3dToPixel(cv::Point3d(out.point.x, out.point.y, out.point.z));
  // camera_info may describe another resolution than the image (binning, resizing)
  if (camera_model_.fullResolution().width > 0 && camera_model_.fullResolution().width != size.width)
  {
    px.x *= static_cast<double>(size.width) / camera_model_.fullResolution().width;
    px.y *= static_cast<double>(size.height) / camera_model_.fullResolution().height;
  }
  if (!std::isfinite(px.x) || !std::isfinite(px.y))
    return std::nullopt;
  return px;
}

void CameraScorerRos::imageCallback(const sensor_msgs::ImageConstPtr& msg)
{
  processImage(msg);  // diagnostics are published by their own timer
}

void CameraScorerRos::processImage(const sensor_msgs::ImageConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  last_image_ = msg;
  cv_bridge::CvImageConstPtr image;
  std::optional<cv::Point2d> target_px;
  CameraScore s;
  const auto t0 = std::chrono::steady_clock::now();
  try
  {
    image = imageToBgr(msg);
    target_px = projectTarget(msg->header, image->image.size());
    s = scorer_->process(image->image, target_px);
  }
  catch (const std::exception& e)  // std::invalid_argument from the checks, cv::Exception from OpenCV
  {
    common_.skip(e.what());
    return;
  }
  last_processing_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  max_processing_ms_ = std::max(max_processing_ms_, last_processing_ms_);
  if (!s.scored)
  {
    ++unscored_;  // nothing has looked at this frame yet (the first whole-frame scan is running)
    return;
  }
  ++frames_;
  ModalityScore::Ptr out(new ModalityScore);
  out->header = msg->header;
  out->modality = common_.input.modality;
  out->detected = s.detected;
  out->score = static_cast<float>(s.score);
  out->track_id = s.track_id;
  if (s.detected)
    ++detected_frames_;
  if (s.detected && target_px && s.box.contains(*target_px))
  {
    // associated with the 3-D target: publish its position in its own frame
    ++associated_;
    out->has_position = true;
    out->header.frame_id = target_->header.frame_id;
    out->position = target_->point;
  }
  score_pub_.publish(out);

  if (debug_pub_.getNumSubscribers() > 0)
  {
    cv_bridge::CvImage debug(msg->header, "bgr8", image->image.clone());
    for (const auto& d : s.detections)
      cv::rectangle(debug.image, d.box, cv::Scalar(200, 200, 0), 1);
    if (s.track_id)
    {
      const cv::Scalar colour = s.detected ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 140, 255);
      cv::rectangle(debug.image, s.box, colour, 3);
      char label[64];
      std::snprintf(label, sizeof(label), "#%u %.2f", s.track_id, s.score);
      cv::putText(debug.image, label, cv::Point(cvRound(s.box.x), std::max(15, cvRound(s.box.y) - 5)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2);
    }
    if (target_px)
      cv::drawMarker(debug.image, *target_px, cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 20, 2);
    debug_pub_.publish(debug.toImageMsg());
  }
}

void CameraScorerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::mutex> lock(mutex_);
  status.add("detected frames", static_cast<unsigned>(detected_frames_));
  status.add("bad targets", static_cast<unsigned>(bad_targets_));
  status.add("associated with target", static_cast<unsigned>(associated_));
  status.add("full scans", static_cast<unsigned>(scorer_->fullScans()));
  status.add("full scan thread", scorer_->parameters().full_scan_thread);
  status.addf("full scan (ms)", "%.1f", scorer_->lastScanMilliseconds());
  status.add("full scan errors", static_cast<unsigned>(scorer_->scanErrors()));
  status.add("frames before the first scan", static_cast<unsigned>(unscored_));
  status.addf("processing (ms)", "%.1f", last_processing_ms_);
  status.addf("processing max (ms)", "%.1f", max_processing_ms_);
  common_.summarize(status, frames_, "frames", "target transform failures");
  if (scorer_->scanErrors() > 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "whole-frame scans fail: " + scorer_->lastScanError());
}

}  // namespace reliability_fusion
