// Interface tests of the fusion nodelet and node (issue 3, tests 1-7): real master, real nodelet
// manager, simulated time driven by this test through /clock. The tests run in the order written
// and share one timeline; each says what it expects of the state the previous ones left.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/client.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>

#include "reliability_fusion/FusedScore.h"
#include "rostest_harness.h"
#include "reliability_fusion/FusionConfig.h"
#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/fusion/fusion_core.h"

using reliability_fusion::FusedScore;
using reliability_fusion::ModalityScore;

namespace
{

constexpr double kPeriod = 0.1;  // ~rate 10 Hz in fusion_test_params.yaml
const char* kInstances[] = { "nodelet", "node" };

struct Harness
{
  ros::NodeHandle nh;
  ros::Publisher clock_pub, camera_pub, cloud_pub;
  ros::Subscriber fused_subs[2];
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<FusedScore::ConstPtr> fused[2];
  reliability_fusion::rostest::Monitor monitor{ nh };
  ros::Time now;
  std::vector<double> camera_sent, cloud_sent;  // valid scores sent in the consistency test

  Harness()
  {
    clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    camera_pub = nh.advertise<ModalityScore>("/camera/score", 100);
    cloud_pub = nh.advertise<ModalityScore>("/cloud/score", 100);
    for (int i = 0; i < 2; ++i)
    {
      fused_subs[i] = nh.subscribe<FusedScore>(std::string("/") + kInstances[i] + "/fused", 1000,
                                               [this, i](const FusedScore::ConstPtr& m) {
                                                 std::lock_guard<std::mutex> l(mutex);
                                                 fused[i].push_back(m);
                                                 cv.notify_all();
                                               });
    }
  }

  bool connected()
  {
    return camera_pub.getNumSubscribers() >= 2 && cloud_pub.getNumSubscribers() >= 2 &&
           fused_subs[0].getNumPublishers() >= 1 && fused_subs[1].getNumPublishers() >= 1 &&
           clock_pub.getNumSubscribers() >= 3;
  }

  void setClock(const ros::Time& t)
  {
    rosgraph_msgs::Clock c;
    c.clock = t;
    now = t;
    clock_pub.publish(c);
  }

  static ModalityScore::Ptr score(const std::string& modality, double value, const ros::Time& stamp)
  {
    ModalityScore::Ptr m(new ModalityScore);
    m->header.stamp = stamp;
    m->header.frame_id = "base_link";
    m->modality = modality;
    m->detected = true;
    m->score = static_cast<float>(value);
    return m;
  }

  void sendCamera(double v) { camera_pub.publish(score("camera", v, now)); }
  void sendCloud(double v) { cloud_pub.publish(score("cloud", v, now)); }

  // Waits for both instances to publish the step stamped `stamp`.
  bool waitForStep(const ros::Time& stamp, double seconds = 3.0)
  {
    std::unique_lock<std::mutex> l(mutex);
    return cv.wait_for(l, std::chrono::duration<double>(seconds), [&] {
      for (int i = 0; i < 2; ++i)
        if (fused[i].empty() || fused[i].back()->header.stamp != stamp)
          return false;
      return true;
    });
  }

  // Lets the scores sent so far arrive, advances the clock one period and waits for the step.
  bool step()
  {
    ros::WallDuration(0.06).sleep();
    setClock(now + ros::Duration(kPeriod));
    return waitForStep(now);
  }

  FusedScore::ConstPtr last(int i)
  {
    std::lock_guard<std::mutex> l(mutex);
    return fused[i].empty() ? nullptr : fused[i].back();
  }

  std::size_t count(int i)
  {
    std::lock_guard<std::mutex> l(mutex);
    return fused[i].size();
  }

  // The newest diagnostics status of an instance ("fusion" task).
  bool status(int i, diagnostic_msgs::DiagnosticStatus& out)
  {
    return monitor.status(std::string(i == 0 ? "fusion_nodelet" : "fusion_node") + ": fusion", out);
  }

  std::size_t logsContaining(const std::string& a, const std::string& b) { return monitor.logsContaining(a, b); }
};

Harness* h = nullptr;

std::string value(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key)
{
  return reliability_fusion::rostest::valueOf(s, key);
}

// const char*, not std::string: g++ 13+ takes the temporary string for a dangling reference.
const reliability_fusion::ModalityState& state(const FusedScore& f, const char* name)
{
  for (const auto& m : f.modalities)
    if (m.modality == name)
      return m;
  throw std::runtime_error(std::string("no modality ") + name);
}

}  // namespace

// 1. A scripted two-modality sequence: every FusedScore equals the core fed the same sequence.
TEST(FusionInterfaces, ConsistencyWithTheCore)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (!h->connected() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(h->connected()) << "the fusion nodelet and node did not connect";
  h->setClock(ros::Time(1000.0));
  ASSERT_TRUE(h->waitForStep(ros::Time(1000.0), 10.0)) << "no FusedScore at the first clock tick";

  // Warm-up until both instances have a frame-synchronous step (the first messages on new
  // connections can be lost). Constant values, so a lost one does not shift the reconstruction.
  bool synchronous = false;
  for (int k = 0; k < 30 && !synchronous; ++k)
  {
    h->camera_sent.push_back(0.85);
    h->cloud_sent.push_back(0.6);
    h->sendCamera(0.85);
    h->sendCloud(0.6);
    ASSERT_TRUE(h->step());
    synchronous = true;
    for (int i = 0; i < 2; ++i)
      synchronous = synchronous && state(*h->last(i), "camera").new_scores == 1 &&
                    state(*h->last(i), "cloud").new_scores == 1;
  }
  ASSERT_TRUE(synchronous) << "scores did not reach both instances";
  const std::size_t warmup = h->camera_sent.size();

  std::mt19937 rng(5);
  std::normal_distribution<double> camera_noise(0.0, 0.02), cloud_noise(0.0, 0.2);
  for (int k = 0; k < 40; ++k)
  {
    const double c = std::clamp(0.85 + camera_noise(rng), 0.0, 1.0);
    const double l = std::clamp(0.6 + cloud_noise(rng), 0.0, 1.0);
    h->camera_sent.push_back(c);
    h->cloud_sent.push_back(l);
    h->sendCamera(c);
    h->sendCloud(l);
    ASSERT_TRUE(h->step()) << "no FusedScore at step " << k;
  }

  reliability_fusion::FusionParameters p;  // = fusion_test_params.yaml (thesis mode)
  for (int i = 0; i < 2; ++i)
  {
    SCOPED_TRACE(kInstances[i]);
    std::vector<FusedScore::ConstPtr> msgs;
    {
      std::lock_guard<std::mutex> l(h->mutex);
      msgs = h->fused[i];
    }
    ASSERT_GE(msgs.size(), 41u);
    EXPECT_EQ(msgs.front()->step, 1u) << "the first step was missed";
    reliability_fusion::FusionCore core(p, { "camera", "cloud" });
    std::size_t next_camera = 0, next_cloud = 0, scripted = 0;
    // the warm-up values are all equal: skip the ones this instance lost
    std::size_t camera_received = 0, cloud_received = 0;
    for (const auto& m : msgs)
    {
      camera_received += state(*m, "camera").new_scores;
      cloud_received += state(*m, "cloud").new_scores;
    }
    ASSERT_LE(camera_received, h->camera_sent.size());
    ASSERT_GE(camera_received + warmup, h->camera_sent.size()) << "a scripted score was lost";
    next_camera = h->camera_sent.size() - camera_received;
    next_cloud = h->cloud_sent.size() - cloud_received;
    for (const auto& m : msgs)
    {
      const auto& cam = state(*m, "camera");
      const auto& cld = state(*m, "cloud");
      const double t = m->header.stamp.toSec();
      reliability_fusion::ScoreInput in;
      in.stamp = t;
      for (uint32_t n = 0; n < cam.new_scores; ++n)
      {
        in.score = static_cast<float>(h->camera_sent.at(next_camera++));
        core.addScore(0, in, t);
      }
      for (uint32_t n = 0; n < cld.new_scores; ++n)
      {
        in.score = static_cast<float>(h->cloud_sent.at(next_cloud++));
        core.addScore(1, in, t);
      }
      if (next_camera > warmup)
      {
        ++scripted;
        EXPECT_EQ(cam.new_scores, 1u) << "step " << m->step << " is not frame-synchronous";
        EXPECT_EQ(cld.new_scores, 1u) << "step " << m->step << " is not frame-synchronous";
      }
      const reliability_fusion::FusionResult r = core.step(t);
      EXPECT_EQ(m->mode, "thesis");
      EXPECT_EQ(m->step, r.step);
      EXPECT_NEAR(m->score, r.fused, 1e-6);
      EXPECT_NEAR(m->variance, r.variance, 1e-9);
      EXPECT_NEAR(m->prior_mean, r.prior_mean, 1e-6);
      EXPECT_NEAR(m->prior_variance, r.prior_variance, 1e-9);
      EXPECT_NEAR(m->prior_weight, r.prior_weight, 1e-6);
      EXPECT_EQ(m->detected, r.detected);
      EXPECT_EQ(m->level, static_cast<uint8_t>(r.level));
      EXPECT_EQ(m->num_present, r.num_present);
      EXPECT_EQ(cam.present, r.modalities[0].present);
      EXPECT_EQ(cld.present, r.modalities[1].present);
      EXPECT_NEAR(cam.weight, r.modalities[0].weight, 1e-6);
      EXPECT_NEAR(cld.weight, r.modalities[1].weight, 1e-6);
      if (r.modalities[0].present)
      {
        EXPECT_NEAR(cam.mean, r.modalities[0].mean, 1e-6);
        EXPECT_NEAR(cam.variance, r.modalities[0].variance, 1e-9);
      }
      if (!std::isnan(r.average))
      {
        EXPECT_NEAR(m->average, r.average, 1e-6);
        EXPECT_NEAR(m->maximum, r.maximum, 1e-6);
      }
      else
      {
        EXPECT_TRUE(std::isnan(m->average));
      }
      if (::testing::Test::HasFailure())
        FAIL() << "first difference at step " << m->step;
    }
    EXPECT_EQ(scripted, 40u);
    EXPECT_EQ(next_camera, h->camera_sent.size());
    EXPECT_EQ(next_cloud, h->cloud_sent.size());
    // the stable camera dominates the noisy cloud
    const auto& final_state = *msgs.back();
    EXPECT_GT(state(final_state, "camera").weight, 10 * state(final_state, "cloud").weight);
  }
}

// 2. Dropout: the camera stops; it is missing at once, the fused score follows the cloud and the
// prior (eqs. 8-9), diagnostics go WARN; when the camera comes back it is used again.
TEST(FusionInterfaces, DropoutOfOneModality)
{
  for (int k = 0; k < 25; ++k)
  {
    h->sendCloud(0.6);
    ASSERT_TRUE(h->step());
    for (int i = 0; i < 2; ++i)
    {
      const auto m = h->last(i);
      const auto& cam = state(*m, "camera");
      const auto& cld = state(*m, "cloud");
      EXPECT_FALSE(cam.present) << kInstances[i] << " step " << k;
      EXPECT_DOUBLE_EQ(cam.weight, 0.0);
      ASSERT_TRUE(cld.present);
      const double expected = (cld.mean / cld.variance + m->prior_mean / m->prior_variance) /
                              (1.0 / cld.variance + 1.0 / m->prior_variance);
      EXPECT_NEAR(m->score, expected, 1e-9);
      EXPECT_EQ(m->num_present, 1u);
      EXPECT_NEAR(cam.age, kPeriod * (k + 2), 1e-6);  // its last score was one step old
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    diagnostic_msgs::DiagnosticStatus s;
    ASSERT_TRUE(h->status(i, s)) << kInstances[i] << ": no diagnostics";
    EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::WARN) << kInstances[i] << ": " << s.message;
    EXPECT_NE(s.message.find("camera"), std::string::npos) << s.message;
    EXPECT_EQ(value(s, "camera stale"), "true");
    EXPECT_EQ(value(s, "cloud stale"), "false");
  }
  h->sendCamera(0.85);
  h->sendCloud(0.6);
  ASSERT_TRUE(h->step());
  for (int i = 0; i < 2; ++i)
  {
    const auto& cam = state(*h->last(i), "camera");
    EXPECT_TRUE(cam.present) << kInstances[i];
    EXPECT_GT(cam.weight, 0.0);
    EXPECT_EQ(cam.window_fill, 5u);
  }
}

// 3. Both modalities silent: the prior alone, diagnostics ERROR, publishing goes on.
TEST(FusionInterfaces, BothModalitiesSilent)
{
  const std::size_t before[2] = { h->count(0), h->count(1) };
  double previous[2] = { h->last(0)->score, h->last(1)->score };
  for (int k = 0; k < 25; ++k)
  {
    ASSERT_TRUE(h->step()) << "publishing stopped at silent step " << k;
    for (int i = 0; i < 2; ++i)
    {
      const auto m = h->last(i);
      EXPECT_EQ(m->num_present, 0u);
      EXPECT_DOUBLE_EQ(m->prior_weight, 1.0);
      EXPECT_DOUBLE_EQ(m->score, previous[i]);  // q = 0: the prior carries on unchanged
      EXPECT_FALSE(m->has_position);
      EXPECT_TRUE(std::isnan(m->average));
      previous[i] = m->score;
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    EXPECT_EQ(h->count(i) - before[i], 25u);
    diagnostic_msgs::DiagnosticStatus s;
    ASSERT_TRUE(h->status(i, s));
    EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::ERROR) << kInstances[i] << ": " << s.message;
  }
}

// Positions: transformed into ~output_frame with tf2 and fused by weight; a missing transform
// publishes without that position.
TEST(FusionInterfaces, PositionsAreTransformedAndWeighted)
{
  for (int k = 0; k < 3; ++k)
  {
    auto cam = Harness::score("camera", 0.8 + 0.01 * k, h->now);
    cam->header.frame_id = "camera_link";  // static tf base_link -> camera_link: (0.1, 0, 1.0)
    cam->has_position = true;
    cam->position.x = 1.0;
    auto cld = Harness::score("cloud", 0.7 - 0.05 * k, h->now);
    cld->has_position = true;
    cld->position.x = 2.0;
    cld->position.y = 1.0;
    h->camera_pub.publish(cam);
    h->cloud_pub.publish(cld);
    ASSERT_TRUE(h->step());
  }
  for (int i = 0; i < 2; ++i)
  {
    const auto m = h->last(i);
    const auto& cam = state(*m, "camera");
    const auto& cld = state(*m, "cloud");
    ASSERT_TRUE(cam.has_position);
    EXPECT_NEAR(cam.position.x, 1.1, 1e-9);
    EXPECT_NEAR(cam.position.z, 1.0, 1e-9);
    ASSERT_TRUE(cld.has_position);
    ASSERT_TRUE(m->has_position);
    EXPECT_EQ(m->header.frame_id, "base_link");
    const double wc = cam.weight, wl = cld.weight;
    EXPECT_NEAR(m->position.x, (wc * 1.1 + wl * 2.0) / (wc + wl), 1e-9);
    EXPECT_NEAR(m->position.y, (wl * 1.0) / (wc + wl), 1e-9);
    EXPECT_NEAR(m->position.z, (wc * 1.0) / (wc + wl), 1e-9);
  }
  auto cam = Harness::score("camera", 0.8, h->now);
  cam->header.frame_id = "camera_link";
  cam->has_position = true;
  auto cld = Harness::score("cloud", 0.6, h->now);
  cld->header.frame_id = "no_such_frame";
  cld->has_position = true;
  h->camera_pub.publish(cam);
  h->cloud_pub.publish(cld);
  ASSERT_TRUE(h->step());
  for (int i = 0; i < 2; ++i)
  {
    const auto m = h->last(i);
    EXPECT_FALSE(state(*m, "cloud").has_position) << kInstances[i];
    EXPECT_TRUE(state(*m, "cloud").present);
    ASSERT_TRUE(m->has_position);
    EXPECT_NEAR(m->position.x, 0.1, 1e-9);  // the camera's position alone
  }
}

// 5. Bad inputs: NaN and inf rejected, 7.5 clamped to 1, an empty or unknown modality name
// rejected; all counted in FusedScore and diagnostics; nothing crashes.
TEST(FusionInterfaces, BadInputsAreRejectedOrClampedAndCounted)
{
  const auto before = state(*h->last(0), "camera");
  const double values[] = { std::nan(""), std::numeric_limits<double>::infinity(), 7.5 };
  for (double v : values)
  {
    h->sendCamera(v);
    h->sendCloud(0.6);
    ASSERT_TRUE(h->step());
  }
  for (int i = 0; i < 2; ++i)
    EXPECT_DOUBLE_EQ(state(*h->last(i), "camera").latest_score, 1.0) << kInstances[i];
  h->camera_pub.publish(Harness::score("", 0.5, h->now));
  h->camera_pub.publish(Harness::score("radar", 0.5, h->now));
  h->sendCloud(0.6);
  ASSERT_TRUE(h->step());
  // stamps far in the future (unsynchronised clocks) and out of any range: rejected, no crash
  h->camera_pub.publish(Harness::score("camera", 0.5, h->now + ros::Duration(100.0)));
  h->camera_pub.publish(Harness::score("camera", 0.5, ros::Time(4294967295u, 0)));
  // a scorer that looked and saw nobody: missing (~no_detection: missing), counted, and alive
  auto nobody = Harness::score("camera", 0.9, h->now);
  nobody->detected = false;
  h->camera_pub.publish(nobody);
  h->sendCloud(0.6);
  ASSERT_TRUE(h->step());
  for (int i = 0; i < 2; ++i)
  {
    const auto& cam = state(*h->last(i), "camera");
    EXPECT_FALSE(cam.present) << kInstances[i];
    EXPECT_EQ(cam.not_detected - before.not_detected, 1u) << kInstances[i];
    EXPECT_NEAR(cam.age, kPeriod, 1e-6) << "a not-detected message keeps the modality alive";
  }
  h->sendCloud(0.6);
  ASSERT_TRUE(h->step());
  for (int i = 0; i < 2; ++i)
  {
    const auto& cam = state(*h->last(i), "camera");
    EXPECT_EQ(cam.rejected - before.rejected, 6u) << kInstances[i];
    EXPECT_EQ(cam.clamped - before.clamped, 1u) << kInstances[i];
    EXPECT_DOUBLE_EQ(cam.latest_score, 1.0);
    EXPECT_TRUE(std::isfinite(h->last(i)->score));
  }
  // diagnostics are published once a (simulated) second: run until a fresh one arrives
  for (int k = 0; k < 12; ++k)
  {
    h->sendCloud(0.6);
    ASSERT_TRUE(h->step());
  }
  for (int i = 0; i < 2; ++i)
  {
    diagnostic_msgs::DiagnosticStatus s;
    ASSERT_TRUE(h->status(i, s));
    EXPECT_EQ(value(s, "camera rejected non-finite"), "2") << kInstances[i];
    EXPECT_EQ(value(s, "camera rejected wrong modality"), "2") << kInstances[i];
    EXPECT_EQ(value(s, "camera clamped"), "1") << kInstances[i];
    EXPECT_EQ(value(s, "cloud transform failures"), "1") << kInstances[i];
    EXPECT_EQ(value(s, "camera rejected future stamp"), "2") << kInstances[i];
  }
}

// 4. The clock jumps backwards (a bag restarted): windows and prior reset, one warning, no crash.
TEST(FusionInterfaces, TimeJumpBackwardsResets)
{
  ASSERT_EQ(h->logsContaining("time jumped backwards", "fusion_nodelet"), 0u);
  h->setClock(ros::Time(500.0));
  ros::WallDuration(0.3).sleep();
  h->sendCamera(0.9);
  h->sendCloud(0.9);
  ASSERT_TRUE(h->step()) << "no FusedScore after the clock jumped back";
  for (int i = 0; i < 2; ++i)
  {
    const auto m = h->last(i);
    EXPECT_LE(m->step, 3u) << kInstances[i];
    EXPECT_LE(state(*m, "camera").window_fill, 1u) << kInstances[i];
    EXPECT_DOUBLE_EQ(m->prior_mean, 0.5) << kInstances[i];
    EXPECT_DOUBLE_EQ(m->prior_variance, 0.0025) << kInstances[i];
  }
  for (int k = 0; k < 3; ++k)
  {
    h->sendCamera(0.9);
    h->sendCloud(0.9);
    ASSERT_TRUE(h->step());
  }
  for (int i = 0; i < 2; ++i)
  {
    EXPECT_EQ(h->last(i)->num_present, 2u);
  }
  ros::WallDuration(0.5).sleep();  // let /rosout deliver
  EXPECT_EQ(h->logsContaining("time jumped backwards", "fusion_nodelet"), 1u);
  EXPECT_EQ(h->logsContaining("time jumped backwards", "fusion_node:"), 1u);
}

// 7. Node and nodelet: identical output for every step both published.
TEST(FusionInterfaces, NodeAndNodeletParity)
{
  std::map<std::pair<int64_t, uint32_t>, FusedScore::ConstPtr> nodelet;
  std::vector<FusedScore::ConstPtr> node;
  {
    std::lock_guard<std::mutex> l(h->mutex);
    for (const auto& m : h->fused[0])
      nodelet[{ m->header.stamp.toNSec(), m->step }] = m;
    node = h->fused[1];
  }
  std::size_t compared = 0;
  for (const auto& b : node)
  {
    const auto it = nodelet.find({ b->header.stamp.toNSec(), b->step });
    if (it == nodelet.end())
      continue;
    // When the clock first starts (two timer firings at 1000.0) and right after it jumps back,
    // whether an instance's timer or its first score comes first is a race between two topics
    // (/clock and the scores): those steps may differ between instances.
    if (b->header.stamp == ros::Time(1000.0) ||
        (b->header.stamp >= ros::Time(500.0) && b->header.stamp <= ros::Time(501.0)))
      continue;
    const auto& a = it->second;
    ++compared;
    EXPECT_DOUBLE_EQ(a->score, b->score) << "step " << b->step;
    EXPECT_DOUBLE_EQ(a->prior_variance, b->prior_variance);
    EXPECT_EQ(a->level, b->level);
    EXPECT_EQ(a->has_position, b->has_position);
    ASSERT_EQ(a->modalities.size(), b->modalities.size());
    for (std::size_t k = 0; k < a->modalities.size(); ++k)
    {
      EXPECT_DOUBLE_EQ(a->modalities[k].weight, b->modalities[k].weight);
      EXPECT_EQ(a->modalities[k].window_fill, b->modalities[k].window_fill)
          << "step " << b->step << " at " << b->header.stamp.toSec() << " s, modality " << k;
    }
  }
  EXPECT_GE(compared, 100u);
  EXPECT_GE(compared + 12, node.size());
}

// 6. Bad parameters: loading fails with a message naming the parameter and its range, both as a
// nodelet in the real manager and as the plain node.
TEST(FusionInterfaces, BadParametersRefuseToLoad)
{
  struct Case
  {
    std::string param, yaml, message;
  };
  const std::vector<Case> cases{
    { "window", "1", "~window = 1 is out of range: ~window must be an integer in [2, 1000000]" },
    { "window", "2000000", "~window = 2000000 is out of range: ~window must be an integer in [2, 1000000]" },
    { "window", "abc", "~window = 'abc' is out of range: ~window must be an integer in [2, 1000000]" },
    { "prior_mean", "1.5", "~prior_mean = 1.5 is out of range: ~prior_mean must be in [0, 1]" },
    { "prior_mean", "'high'", "~prior_mean = 'high' is out of range: ~prior_mean must be a number in [0, 1]" },
    { "prior_std", "0", "~prior_std = 0 is out of range: ~prior_std must be in [1e-6, 10] (> 0)" },
    { "prior_std", "1.0e-170", "~prior_std = 1e-170 is out of range: ~prior_std must be in [1e-6, 10] (> 0)" },
    { "epsilon", "-1", "~epsilon = -1 is out of range: ~epsilon must be in [1e-12, 1] (> 0)" },
    { "epsilon", "1.0e-320", "~epsilon = " },
    { "process_noise", "-0.5", "~process_noise = -0.5 is out of range: ~process_noise must be in [0, 1] (>= 0)" },
    { "process_noise", "1.0e+308", "~process_noise = 1e+308 is out of range: ~process_noise must be in [0, 1] (>= 0)" },
    { "threshold", "1.5", "~threshold = 1.5 is out of range: ~threshold must be in [0, 1]" },
    { "brake_threshold", "0.1", "~brake_threshold = 0.1 is out of range: ~brake_threshold must be in [slow_threshold" },
    { "rate", "0", "~rate = 0 is out of range: ~rate must be in (0, 1000] Hz" },
    { "timeout", "-1", "~timeout = -1 is out of range: ~timeout must be in [0.001, 3600] s" },
    { "no_detection", "sometimes",
      "~no_detection = 'sometimes' is out of range: ~no_detection must be 'auto', 'missing' or 'zero'" },
    { "mode", "fast", "~mode = 'fast' is out of range: ~mode must be 'robot' or 'thesis'" },
    { "process_noise_rate", "0", "~process_noise_rate = 0 is out of range: ~process_noise_rate must be in [1e-4, 100]" },
    { "variance_floor", "0.5", "~variance_floor = 0.5 is out of range: ~variance_floor must be in [1e-4, 0.25]" },
    { "clear_confidence", "-2", "~clear_confidence = -2 is out of range: ~clear_confidence must be in [0, 10]" },
    { "blind_level", "clear", "~blind_level = 'clear' is out of range: ~blind_level must be 'slow' or 'brake'" },
    { "output_frame", "''", "~output_frame = '' is out of range: ~output_frame must be a non-empty frame id" },
    { "modalities", "[]", "~modalities = [] is out of range: ~modalities must be a non-empty list" },
    { "modalities", "[camera, camera]", "~modalities = ['camera', 'camera'] is out of range" },
    { "queue_size", "0", "~queue_size = 0 is out of range: ~queue_size must be an integer in [1, 10000]" },
  };
  int k = 0;
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.param + " = " + c.yaml);
    const std::string name = "/bad_" + std::to_string(k++);
    // the value through the YAML parser, as a launch file would set it
    const std::string set = "rosparam set " + name + "/" + c.param + " \"" + c.yaml + "\"";
    ASSERT_EQ(std::system(set.c_str()), 0) << set;
    XmlRpc::XmlRpcValue v;
    ASSERT_TRUE(h->nh.getParam(name + "/" + c.param, v));
    EXPECT_TRUE(reliability_fusion::rostest::refusesToLoad(h->nh, h->monitor, "/manager",
                                                           "reliability_fusion/FusionNodelet", name, c.param, v,
                                                           c.message));
    EXPECT_TRUE(reliability_fusion::rostest::nodeRefuses(FUSION_NODE_EXECUTABLE, name + "_node", c.param, c.yaml,
                                                         c.message));
  }
  // and the nodelet and node that loaded with good parameters are still publishing
  ASSERT_TRUE(h->step());
}

// 8. dynamic_reconfigure: the mode and the robot parameters change at run time on both instances;
// a combination that fails validation is refused and the values in effect are put back.
TEST(FusionInterfaces, DynamicReconfigureSwitchesModeAndRefusesBadValues)
{
  for (int i = 0; i < 2; ++i)
  {
    SCOPED_TRACE(kInstances[i]);
    const std::string name = std::string("/") + kInstances[i] + (i == 0 ? "/fusion_nodelet" : "/fusion_node");
    dynamic_reconfigure::Client<reliability_fusion::FusionConfig> client(name);
    reliability_fusion::FusionConfig config;
    ASSERT_TRUE(client.getCurrentConfiguration(config, ros::Duration(10.0)));
    EXPECT_EQ(config.mode, "thesis");
    EXPECT_EQ(config.window, 5) << "the server starts from the parameters in effect, not the .cfg defaults";
    config.mode = "robot";
    config.process_noise_rate = 4.0;
    ASSERT_TRUE(client.setConfiguration(config));
    reliability_fusion::FusionConfig refused = config;
    refused.slow_threshold = 0.8;
    refused.brake_threshold = 0.5;
    ASSERT_TRUE(client.setConfiguration(refused));  // the call succeeds; the values are put back
    EXPECT_DOUBLE_EQ(refused.slow_threshold, 0.3);
    EXPECT_DOUBLE_EQ(refused.brake_threshold, 0.7);
    EXPECT_DOUBLE_EQ(refused.process_noise_rate, 4.0);
  }
  h->sendCamera(0.9);
  h->sendCloud(0.9);
  ASSERT_TRUE(h->step());
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(h->last(i)->mode, "robot") << kInstances[i];
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fusion_interfaces");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness harness;
  h = &harness;
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  h = nullptr;
  return result;
}
