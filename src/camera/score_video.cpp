#include "reliability_fusion/camera/score_video.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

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
         "  --hog-gain G --hog-offset O        logistic of the HOG SVM margin (3, 0.5)\n"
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
         "  --help\n";
}

namespace
{
double num(const std::string& o, const std::string& v)
{
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0')
    throw std::invalid_argument("option " + o + ": '" + v + "' is not a number");
  return d;
}
int integer(const std::string& o, const std::string& v)
{
  const double d = num(o, v);
  if (d != static_cast<int>(d))
    throw std::invalid_argument("option " + o + ": '" + v + "' is not an integer");
  return static_cast<int>(d);
}
}  // namespace

ScoreVideoOptions parseScoreVideoArguments(const std::vector<std::string>& args)
{
  ScoreVideoOptions o;
  CameraScorerParameters& p = o.scorer;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h")
    {
      o.help = true;
      continue;
    }
    if (a == "--each")
    {
      o.each = true;
      continue;
    }
    if (a.rfind("--", 0) != 0)
    {
      o.inputs.push_back(a);
      continue;
    }
    if (i + 1 >= args.size())
      throw std::invalid_argument("option " + a + " needs a value");
    const std::string v = args[++i];
    if (a == "--detectors") p.detectors = v;
    else if (a == "--max-width") p.max_width = integer(a, v);
    else if (a == "--full-scan-every") p.full_scan_every = integer(a, v);
    else if (a == "--roi-margin") p.roi_margin = num(a, v);
    else if (a == "--lost-frames") p.tracker.lost_frames = integer(a, v);
    else if (a == "--iou-gate") p.tracker.iou_gate = num(a, v);
    else if (a == "--start-score") p.tracker.start_score = num(a, v);
    else if (a == "--hog-gain") p.hog.gain = num(a, v);
    else if (a == "--hog-offset") p.hog.offset = num(a, v);
    else if (a == "--dnn-model") p.dnn.model = v;
    else if (a == "--dnn-config") p.dnn.config = v;
    else if (a == "--dnn-width") p.dnn.input_width = integer(a, v);
    else if (a == "--dnn-height") p.dnn.input_height = integer(a, v);
    else if (a == "--dnn-class") p.dnn.person_class = integer(a, v);
    else if (a == "--dnn-scale") p.dnn.scale = num(a, v);
    else if (a == "--dnn-floor") p.dnn.confidence_floor = num(a, v);
    else if (a == "--dnn-multiply-objectness") p.dnn.multiply_objectness = num(a, v) != 0.0;
    else if (a == "--ssd-model") p.ssd.model = v;
    else if (a == "--ssd-config") p.ssd.config = v;
    else if (a == "--ssd-width") p.ssd.input_width = integer(a, v);
    else if (a == "--ssd-height") p.ssd.input_height = integer(a, v);
    else if (a == "--ssd-keep-aspect") p.ssd.keep_aspect = num(a, v) != 0.0;
    else if (a == "--ssd-tiles") p.ssd.tiles = num(a, v) != 0.0;
    else if (a == "--ssd-region-size") p.ssd.region_size = integer(a, v);
    else if (a == "--ssd-floor") p.ssd.confidence_floor = num(a, v);
    else if (a == "--ssd-nms-iou") p.ssd.nms_iou = num(a, v);
    else if (a == "--nms-iou") p.nms_iou = num(a, v);
    else if (a == "--ssd-gain") p.ssd.gain = num(a, v);
    else if (a == "--ssd-offset") p.ssd.offset = num(a, v);
    else if (a == "--hog-daimler-gain") p.hog_daimler.gain = num(a, v);
    else if (a == "--hog-daimler-offset") p.hog_daimler.offset = num(a, v);
    else if (a == "--upperbody-gain") p.upperbody.gain = num(a, v);
    else if (a == "--upperbody-offset") p.upperbody.offset = num(a, v);
    else if (a == "--face-gain") p.face.gain = num(a, v);
    else if (a == "--face-offset") p.face.offset = num(a, v);
    else if (a == "--members") o.members = v;
    else if (a == "--frames") o.max_frames = integer(a, v);
    else if (a == "--detections") o.detections = v;
    else throw std::invalid_argument("unknown option " + a + " (see --help)");
  }
  if (!o.help)
  {
    p.validate();
    if (o.inputs.empty())
      throw std::invalid_argument("no input: give a video file or image files");
  }
  return o;
}

namespace
{
/// Opens a detection CSV (nothing to do for an empty path); false with a message when it cannot.
bool openDetectionCsv(const std::string& path, std::ofstream& file, std::ostream& err)
{
  if (path.empty())
    return true;
  file.open(path);
  if (!file)
  {
    err << "score_video: cannot write '" << path << "'\n";
    return false;
  }
  file << "frame,source,score,raw,x,y,width,height\n";
  return true;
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
}  // namespace

int scoreVideoMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  ScoreVideoOptions o;
  try
  {
    o = parseScoreVideoArguments(args);
  }
  catch (const std::invalid_argument& e)
  {
    err << "score_video: " << e.what() << "\n";
    return 2;
  }
  if (o.help)
  {
    out << scoreVideoUsage();
    return 0;
  }
  std::unique_ptr<CameraScorer> scorer;
  try
  {
    scorer = std::make_unique<CameraScorer>(o.scorer);
  }
  catch (const std::exception& e)
  {
    err << "score_video: " << e.what() << "\n";
    return 2;
  }
  cv::VideoCapture video;
  const bool is_video = o.inputs.size() == 1 && cv::imread(o.inputs[0]).empty();
  if (is_video && !video.open(o.inputs[0]))
  {
    err << "score_video: cannot read '" << o.inputs[0] << "' as a video or an image\n";
    return 2;
  }
  std::ofstream detections, members;
  if (!openDetectionCsv(o.detections, detections, err) || !openDetectionCsv(o.members, members, err))
    return 2;
  out << "frame,detected,score,x,y,width,height\n";
  char line[256];
  for (long frame = 0; o.max_frames < 0 || frame < o.max_frames; ++frame)
  {
    cv::Mat image;
    if (is_video)
    {
      if (!video.read(image))
        break;
    }
    else
    {
      if (frame >= static_cast<long>(o.inputs.size()))
        break;
      image = cv::imread(o.inputs[static_cast<std::size_t>(frame)]);
      if (image.empty())
      {
        err << "score_video: cannot read image '" << o.inputs[static_cast<std::size_t>(frame)] << "'\n";
        return 2;
      }
    }
    if (o.each)
      scorer->reset();
    if (members.is_open())
      writeDetections(members, frame, scorer->memberDetections(image));
    const CameraScore s = scorer->process(image);
    if (detections.is_open())
      writeDetections(detections, frame, s.detections);
    if (s.detected)
      std::snprintf(line, sizeof(line), "%ld,1,%.6f,%.1f,%.1f,%.1f,%.1f\n", frame, s.score, s.box.x, s.box.y,
                    s.box.width, s.box.height);
    else
      std::snprintf(line, sizeof(line), "%ld,0,0,,,,\n", frame);
    out << line;
  }
  return 0;
}

}  // namespace reliability_fusion
