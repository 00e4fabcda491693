// Command round trip on loopback between two processes: this process writes a
// TwistStamped on rt/bench/cmd_vel (reliable, keep-last 10: the ROS 2 command
// profile), a forked echo process writes it back on rt/bench/echo; one iteration =
// one command there and back. Reports the median and p99 of the round trip (us).
// Uses samples/cyclonedds-local.xml (loopback only), domain 230.
//   ./gw_bench_dds_round_trip [--benchmark_repetitions=N]
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "bench_keystore.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/ros_names.hpp"

namespace {

using namespace gw::dds;
constexpr int kDomain = 230, kSecureDomain = 229;

[[noreturn]] void echoForever(bool secured) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // ends with the benchmark
  Participant p(secured ? kSecureDomain : kDomain,
                secured ? gw::bench::benchSecurity("/bench/b") : LinkSecurity{});
  Reader in(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/bench/cmd_vel", QosProfile::Commands);
  Writer out(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/bench/echo", QosProfile::Commands);
  for (;;) {
    if (!in.waitForData(1.0)) continue;
    in.take([&](const void* s, const dds_sample_info_t&) { out.write(s); });
  }
}

void BM_CommandRoundTrip(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  state.SetLabel(secured ? "DDS Security" : "unauthenticated");
  Participant p(secured ? kSecureDomain : kDomain,
                secured ? gw::bench::benchSecurity("/bench/a") : LinkSecurity{});
  Writer out(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/bench/cmd_vel", QosProfile::Commands);
  Reader in(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/bench/echo", QosProfile::Commands);
  for (int i = 0; i < 1000 && (out.matchedReaders() == 0 || in.matchedWriters() == 0); ++i)
    in.waitForData(0.01);
  if (out.matchedReaders() == 0) {
    state.SkipWithError("echo process not matched within 10 s");
    return;
  }
  std::vector<double> us;
  us.reserve(100000);
  double k = 0;
  for (auto _ : state) {
    auto h = toMsg(gw::VelocityScrew::fourDof(0.01, 0, 0, 0), ++k, "e");
    const auto t0 = std::chrono::steady_clock::now();
    out.write(&h.msg);
    bool back = false;
    while (!back) {
      if (!in.waitForData(1.0)) {
        state.SkipWithError("no echo within 1 s");
        return;
      }
      in.take([&](const void* s, const dds_sample_info_t&) {
        back = back || toSeconds(static_cast<const TwistStampedMsg*>(s)->header.stamp) == k;
      });
    }
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["max_us"] = us.back();
}
BENCHMARK(BM_CommandRoundTrip)
    ->ArgName("secured")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  const std::string uri = std::string("file://") + GW_SOURCE_DIR_DEFAULT + "/samples/cyclonedds-local.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 0);
  gw::bench::benchKeystore();
  if (fork() == 0) echoForever(false);  // before any DDS entity exists in this process
  if (fork() == 0) echoForever(true);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
