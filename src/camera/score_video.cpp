#include "reliability_fusion/camera/score_video.h"

#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

#include "reliability_fusion/camera/image_files.h"
#include "reliability_fusion/io/command_line.h"

namespace reliability_fusion
{

std::string scoreVideoUsage()
{
  return "usage: score_video [options] VIDEO | IMAGE...\n"
         "Runs the camera scorer (detector ensemble + tracker) on a video file or on image files taken\n"
         "as consecutive frames, and writes one CSV row per frame on stdout:\n"
         "  frame,detected,score,x,y,width,height   (the tracked person; box in input pixels)\n"
         "options (the CameraScorerNodelet parameters):\n"
         "  --detectors LIST      comma-separated: ssd, hog, hog_daimler, upperbody, face, dnn (default " +
         std::string(kDefaultDetectors) + ")\n"
         "  --max-width PX        downscale wider frames before detection, 0 = never (1920)\n"
         "  --full-scan-every N   scan the whole frame every N frames and when there is no track (15)\n"
         "  --roi-margin F        search region = predicted box grown by F on each side (0.5)\n"
         "  --lost-frames N       frames without a match before the track is dropped (10)\n"
         "  --iou-gate F          least IoU to continue the track (0.2)\n"
         "  --start-score F       least score that starts a track (0.5)\n"
         "  --hog-gain G --hog-offset O        logistic of the HOG SVM margin (1.9, 0.6)\n"
         "  --dnn-model F --dnn-config F --dnn-width W --dnn-height H --dnn-class C\n"
         "  --dnn-scale S --dnn-floor P --dnn-multiply-objectness 0|1   a user-supplied OpenCV DNN person detector\n"
         "  --ssd-model F --ssd-config F    the SSD graph and its text graph (default: the workspace's models/)\n"
         "  --ssd-width W --ssd-height H    whole-frame input (300x300); --ssd-keep-aspect 0|1 (0)\n"
         "  --ssd-tiles 0|1 --ssd-region-size PX --ssd-floor P --ssd-nms-iou F --ssd-gain G --ssd-offset O\n"
         "                        (1, 160, 0.3, 0.5, fitted)\n"
         "  --nms-iou F           the ensemble's merge of its members' boxes (0.4)\n"
         "  --hog-daimler-gain G --hog-daimler-offset O --upperbody-gain G --upperbody-offset O\n"
         "  --face-gain G --face-offset O   the other members' calibration\n"
         "  --frames N            stop after N frames\n"
         "  --detections FILE     also write every merged detection: frame,source,score,raw,x,y,width,height\n"
         "  --members FILE        also write each member's own whole-frame detections, not merged (calibration):\n"
         "                        frame,source,score,raw,x,y,width,height\n"
         "  --each                score each image on its own (a fresh tracker per image: snapshots, not a sequence)\n"
         "  --help\n"
         "The whole-frame pass runs synchronously (every frame waits for it): the output is deterministic.\n"
         "Images: at most 100 megapixels and 65535 px a side (checked in the header before decoding), and at\n"
         "least 16 px a side after the --max-width downscale.\n"
         "exit status: 0 ok; 2 bad option or any unusable input (one line naming the file and what is wrong)\n";
}

namespace
{
using Setter = std::function<void(CameraScorerParameters&, const std::string& option, const std::string& value)>;

int integer(const std::string& option, const std::string& value)
{
  const double d = optionNumber(option, value);
  if (d != static_cast<double>(static_cast<long long>(d)) || d < std::numeric_limits<int>::min() ||
      d > std::numeric_limits<int>::max())
    throw std::invalid_argument("option " + option + ": '" + value + "' is not an integer");
  return static_cast<int>(d);
}

template <class T>
Setter text(T CameraScorerParameters::*group, std::string T::*field)
{
  return [group, field](CameraScorerParameters& p, const std::string&, const std::string& v) { (p.*group).*field = v; };
}
template <class T>
Setter real(T CameraScorerParameters::*group, double T::*field)
{
  return [group, field](CameraScorerParameters& p, const std::string& o, const std::string& v) {
    (p.*group).*field = optionNumber(o, v);
  };
}
template <class T>
Setter whole(T CameraScorerParameters::*group, int T::*field)
{
  return [group, field](CameraScorerParameters& p, const std::string& o, const std::string& v) {
    (p.*group).*field = integer(o, v);
  };
}
template <class T>
Setter yesNo(T CameraScorerParameters::*group, bool T::*field)
{
  return [group, field](CameraScorerParameters& p, const std::string& o, const std::string& v) {
    (p.*group).*field = optionNumber(o, v) != 0.0;
  };
}

/// The scorer's options: --name VALUE -> its parameter.
const std::map<std::string, Setter>& scorerOptions()
{
  using P = CameraScorerParameters;
  static const std::map<std::string, Setter> table{
    { "--detectors", [](P& p, const std::string&, const std::string& v) { p.detectors = v; } },
    { "--max-width", [](P& p, const std::string& o, const std::string& v) { p.max_width = integer(o, v); } },
    { "--full-scan-every", [](P& p, const std::string& o, const std::string& v) { p.full_scan_every = integer(o, v); } },
    { "--roi-margin", [](P& p, const std::string& o, const std::string& v) { p.roi_margin = optionNumber(o, v); } },
    { "--nms-iou", [](P& p, const std::string& o, const std::string& v) { p.nms_iou = optionNumber(o, v); } },
    { "--lost-frames", whole(&P::tracker, &CameraTrackerParameters::lost_frames) },
    { "--iou-gate", real(&P::tracker, &CameraTrackerParameters::iou_gate) },
    { "--start-score", real(&P::tracker, &CameraTrackerParameters::start_score) },
    { "--hog-gain", real(&P::hog, &HogParameters::gain) },
    { "--hog-offset", real(&P::hog, &HogParameters::offset) },
    { "--hog-daimler-gain", real(&P::hog_daimler, &HogParameters::gain) },
    { "--hog-daimler-offset", real(&P::hog_daimler, &HogParameters::offset) },
    { "--upperbody-gain", real(&P::upperbody, &CascadeParameters::gain) },
    { "--upperbody-offset", real(&P::upperbody, &CascadeParameters::offset) },
    { "--face-gain", real(&P::face, &CascadeParameters::gain) },
    { "--face-offset", real(&P::face, &CascadeParameters::offset) },
    { "--dnn-model", text(&P::dnn, &DnnParameters::model) },
    { "--dnn-config", text(&P::dnn, &DnnParameters::config) },
    { "--dnn-width", whole(&P::dnn, &DnnParameters::input_width) },
    { "--dnn-height", whole(&P::dnn, &DnnParameters::input_height) },
    { "--dnn-class", whole(&P::dnn, &DnnParameters::person_class) },
    { "--dnn-scale", real(&P::dnn, &DnnParameters::scale) },
    { "--dnn-floor", real(&P::dnn, &DnnParameters::confidence_floor) },
    { "--dnn-multiply-objectness", yesNo(&P::dnn, &DnnParameters::multiply_objectness) },
    { "--ssd-model", text(&P::ssd, &SsdParameters::model) },
    { "--ssd-config", text(&P::ssd, &SsdParameters::config) },
    { "--ssd-width", whole(&P::ssd, &SsdParameters::input_width) },
    { "--ssd-height", whole(&P::ssd, &SsdParameters::input_height) },
    { "--ssd-keep-aspect", yesNo(&P::ssd, &SsdParameters::keep_aspect) },
    { "--ssd-tiles", yesNo(&P::ssd, &SsdParameters::tiles) },
    { "--ssd-region-size", whole(&P::ssd, &SsdParameters::region_size) },
    { "--ssd-floor", real(&P::ssd, &SsdParameters::confidence_floor) },
    { "--ssd-nms-iou", real(&P::ssd, &SsdParameters::nms_iou) },
    { "--ssd-gain", real(&P::ssd, &SsdParameters::gain) },
    { "--ssd-offset", real(&P::ssd, &SsdParameters::offset) },
  };
  return table;
}
}  // namespace

ScoreVideoOptions parseScoreVideoArguments(const std::vector<std::string>& args)
{
  std::set<std::string> with_value{ "--frames", "--detections", "--members" };
  for (const auto& kv : scorerOptions())
    with_value.insert(kv.first);
  const CommandLine cl(args, with_value, { "--each" });
  ScoreVideoOptions o;
  o.help = cl.help();
  o.each = cl.flag("--each");
  o.inputs = cl.positionals();
  for (const auto& [option, value] : cl.options())
  {
    const auto it = scorerOptions().find(option);
    if (it != scorerOptions().end())
      it->second(o.scorer, option, value);
  }
  if (cl.value("--frames"))
    o.max_frames = static_cast<long>(cl.count("--frames", 0));
  o.detections = cl.value("--detections").value_or("");
  o.members = cl.value("--members").value_or("");
  if (!o.help)
  {
    o.scorer.full_scan_thread = false;  // deterministic: every frame waits for its whole-frame pass
    o.scorer.validate();
    if (o.inputs.empty())
      throw std::invalid_argument("no input: give a video file or image files");
  }
  return o;
}

namespace
{
/// Opens a detection CSV (nothing to do for an empty path); throws naming the file when it cannot.
void openDetectionCsv(const std::string& path, std::ofstream& file)
{
  if (path.empty())
    return;
  file.open(path);
  if (!file)
    throw std::runtime_error("'" + path + "': cannot be written");
  file << "frame,source,score,raw,x,y,width,height\n";
}

void writeDetections(std::ostream& file, long frame, const std::vector<Detection>& detections)
{
  char line[256];
  for (const auto& d : detections)
  {
    std::snprintf(line, sizeof(line), "%ld,%s,%.6f,%.4f,%.1f,%.1f,%.1f,%.1f\n", frame, d.source.c_str(), d.score, d.raw,
                  d.box.x, d.box.y, d.box.width, d.box.height);
    file << line;
  }
}

/// The frames of the inputs: image files in order (each must decode), or the frames of one video
/// (which must have at least one).
class FrameSource
{
public:
  explicit FrameSource(const std::vector<std::string>& inputs) : inputs_(inputs)
  {
    for (const auto& path : inputs_)
      requireRegularFile(path);
    is_video_ = inputs_.size() == 1 && !isImageFile(inputs_[0]);
    for (const auto& path : inputs_)
      if (inputs_.size() > 1 && !isImageFile(path))
        throw std::runtime_error("'" + path + "': not an image OpenCV reads (several inputs must all be images)");
    if (is_video_ && !video_.open(inputs_[0]))
      throw std::runtime_error("'" + inputs_[0] + "': neither an image nor a video OpenCV can read");
  }

  /// The next frame into `frame` (false at the end); `name`: the file it comes from.
  bool next(cv::Mat& frame, std::string& name)
  {
    if (!is_video_)
    {
      if (index_ >= inputs_.size())
        return false;
      name = inputs_[index_++];
      frame = readImageFile(name);
      return true;
    }
    name = inputs_[0];
    bool ok = false;
    try
    {
      ok = video_.read(frame) && !frame.empty();
    }
    catch (const cv::Exception& e)
    {
      throw std::runtime_error("'" + name + "' (frame " + std::to_string(frames_) + "): " + e.err);
    }
    if (!ok && frames_ == 0)
      throw std::runtime_error("'" + name + "': a video without a readable frame");
    if (ok)
      checkFrameSize(name, frame.size());
    frames_ += ok ? 1 : 0;
    return ok;
  }

private:
  std::vector<std::string> inputs_;
  std::size_t index_ = 0;
  bool is_video_ = false;
  cv::VideoCapture video_;
  long frames_ = 0;
};

void writeScore(std::ostream& out, long frame, const CameraScore& s)
{
  char line[256];
  if (s.detected)
    std::snprintf(line, sizeof(line), "%ld,1,%.6f,%.1f,%.1f,%.1f,%.1f\n", frame, s.score, s.box.x, s.box.y,
                  s.box.width, s.box.height);
  else
    std::snprintf(line, sizeof(line), "%ld,0,0,,,,\n", frame);
  out << line;
}

int scoreVideo(const ScoreVideoOptions& o, std::ostream& out)
{
  // OpenCV's own log lines (a video backend trying a file that is not a video) are not the
  // tool's one-line error
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  CameraScorer scorer(o.scorer);
  FrameSource source(o.inputs);
  std::ofstream detections, members;
  openDetectionCsv(o.detections, detections);
  openDetectionCsv(o.members, members);
  out << "frame,detected,score,x,y,width,height\n";
  cv::Mat image;
  std::string name;
  for (long frame = 0; (o.max_frames < 0 || frame < o.max_frames) && source.next(image, name); ++frame)
  {
    if (o.each)
      scorer.reset();
    CameraScore s;
    try
    {
      if (members.is_open())
        writeDetections(members, frame, scorer.memberDetections(image));
      s = scorer.process(image);
    }
    catch (const std::exception& e)  // a degenerate frame; cv::Exception from a member
    {
      throw std::runtime_error("'" + name + "' (frame " + std::to_string(frame) + "): " + e.what());
    }
    if (detections.is_open())
      writeDetections(detections, frame, s.detections);
    writeScore(out, frame, s);
  }
  return 0;
}
}  // namespace

int scoreVideoMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  return guardedMain("score_video", err, [&]() {
    const ScoreVideoOptions o = parseScoreVideoArguments(args);
    if (o.help)
    {
      out << scoreVideoUsage();
      return 0;
    }
    return scoreVideo(o, out);
  });
}

}  // namespace reliability_fusion
