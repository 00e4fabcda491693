// A 640x480 stereo stream at 30 Hz between two processes on loopback: a forked
// camera process writes left and right sensor_msgs/Image (mono8, best-effort
// keep-last 5 like ROS 2 camera drivers) stamped k/30 s, with the frame number in
// the first pixels; this process reads them with DdsFrameSource (stamp pairing).
// One iteration = one paired frame. Counters: frames lost (number gaps), images
// dropped unpaired, pairing latency. Default 10000 frames (5.5 min) per variant: run it
// once. Two variants side by side: unauthenticated (domain 231) and with DDS Security
// (bench_keystore.hpp: every image signed and encrypted, domain 228).
//   ./gw_bench_dds_stereo_stream [--frames N]
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "bench_keystore.hpp"
#include "middleware/dds_frame_source.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/ros_names.hpp"

namespace {

using namespace gw::dds;
constexpr int kDomain = 231, kSecureDomain = 228;
constexpr double kRateHz = 30;
long g_frames = 10000;

void stamp(cv::Mat& img, uint32_t k) { std::memcpy(img.data, &k, sizeof k); }
uint32_t frameNumber(const cv::Mat& img) {
  uint32_t k = 0;
  std::memcpy(&k, img.data, sizeof k);
  return k;
}

[[noreturn]] void cameraProcess(bool secured) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  Participant p(secured ? kSecureDomain : kDomain,
                secured ? gw::bench::benchSecurity("/bench/b") : LinkSecurity{});
  Writer l(p, &sensor_msgs_msg_dds__Image__desc, "rt/left/image_raw", QosProfile::SensorData);
  Writer r(p, &sensor_msgs_msg_dds__Image__desc, "rt/right/image_raw", QosProfile::SensorData);
  while (l.matchedReaders() == 0 || r.matchedReaders() == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the reader's side settle too
  cv::Mat left(480, 640, CV_8UC1), right(480, 640, CV_8UC1);
  cv::randu(left, 0, 255);
  cv::randu(right, 0, 255);
  auto tick = std::chrono::steady_clock::now();
  for (uint32_t k = 0; k < g_frames + 60; ++k) {
    stamp(left, k);
    stamp(right, k);
    auto hl = toMsg(left, k / kRateHz, "left_camera");
    auto hr = toMsg(right, k / kRateHz, "right_camera");
    l.write(&hl.msg);
    r.write(&hr.msg);
    tick += std::chrono::microseconds(static_cast<long>(1e6 / kRateHz));
    std::this_thread::sleep_until(tick);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  std::_Exit(0);
}

void BM_StereoStream640x480At30Hz(benchmark::State& state, bool secured) {
  auto p = std::make_shared<Participant>(secured ? kSecureDomain : kDomain,
                                         secured ? gw::bench::benchSecurity("/bench/a") : LinkSecurity{});
  DdsFrameSource src(p, "rt/left/image_raw", "rt/right/image_raw", 5.0);
  long lost = 0, received = 0;
  long expected = 0;
  bool failed = false;
  for (auto _ : state) {
    if (failed) continue;
    auto f = src.next();
    if (!f || !f->usable()) {
      state.SkipWithError(f && !f->errors.empty() ? f->errors[0].c_str() : "no frame");
      failed = true;
      continue;
    }
    const long k = frameNumber(f->left);
    if (k != static_cast<long>(frameNumber(f->right)))
      lost += 1'000'000;              // a mispaired frame: never acceptable
    if (received == 0) expected = k;  // frames before the first one received: not counted
    lost += k - expected;
    expected = k + 1;
    ++received;
  }
  state.counters["frames_received"] = static_cast<double>(received);
  state.counters["frames_lost"] = static_cast<double>(lost);
  state.counters["images_dropped_unpaired"] = static_cast<double>(src.imagesDropped());
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--frames") g_frames = std::atol(argv[i + 1]);
  const std::string uri = std::string("file://") + GW_SOURCE_DIR_DEFAULT + "/samples/cyclonedds-local.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 0);
  gw::bench::benchKeystore();
  if (fork() == 0) cameraProcess(false);  // before any DDS entity exists in this process
  if (fork() == 0) cameraProcess(true);
  benchmark::RegisterBenchmark("BM_StereoStream640x480At30Hz/unauthenticated", BM_StereoStream640x480At30Hz,
                               false)
      ->Iterations(g_frames)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_StereoStream640x480At30Hz/secured", BM_StereoStream640x480At30Hz, true)
      ->Iterations(g_frames)
      ->Unit(benchmark::kMillisecond);
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--frames")
      ++i;
    else
      args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
