// bench_ipc: median and p99 round trip (µs) of frame -> reply between two processes.
// A forked child plays the viewer's part (decode the frame, answer one probe per joint);
// the parent is the simulator. The codec alone is timed beside it, to show what the
// transport adds. Numbers only: nothing here asserts a time.
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/codec.h"

namespace ipc = bondsim::ipc;
using std::chrono::milliseconds;

namespace {

constexpr milliseconds kWait{5000};

// the child: owner of the channel, like the viewer; answers frames until bye
[[noreturn]] void serveReplies(const std::string& name) {
  int code = 0;
  try {
    ipc::Channel owner = ipc::Channel::createOwner(name);
    while (true) {
      auto bytes = owner.receive(kWait);
      if (!bytes) {
        code = 4;
        break;
      }
      auto decoded = ipc::decode(*bytes);
      const auto* message = std::get_if<ipc::Message>(&decoded);
      if (message == nullptr) {
        code = 3;
        break;
      }
      const auto* frame = std::get_if<ipc::Frame>(message);
      if (frame == nullptr) break;  // bye
      ipc::Reply reply{frame->time, {}};
      for (const double v : frame->jointValues) reply.probes.push_back({v, 2.0 * v, -v});
      if (!owner.send(ipc::encode(reply), kWait)) {
        code = 4;
        break;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ipc child: %s\n", e.what());
    code = 5;
  }
  std::fflush(stderr);
  ::_exit(code);
}

struct Percentiles {
  double median = 0.0;  // µs
  double p99 = 0.0;     // µs
};

Percentiles percentiles(std::vector<double> samples) {
  if (samples.empty()) return {};
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double q) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::min(samples.size() - 1, rank == 0 ? 0 : rank - 1)];
  };
  return {at(0.5), at(0.99)};
}

ipc::Channel* gClient = nullptr;
std::map<long, Percentiles> gRoundTrip;  // joints -> µs
std::map<long, Percentiles> gCodecOnly;  // joints -> µs

ipc::Frame makeFrame(long joints, double time) {
  ipc::Frame frame{time, {}, {}};
  for (long j = 0; j < joints; ++j)
    frame.jointValues.push_back(0.001 * static_cast<double>(j) + time);
  return frame;
}

void BM_FrameReplyRoundTrip(benchmark::State& state) {
  const long joints = state.range(0);
  std::vector<double> samples;
  double time = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    if (!gClient->send(ipc::encode(makeFrame(joints, time)), kWait)) {
      state.SkipWithError("send timed out");
      break;
    }
    auto bytes = gClient->receive(kWait);
    if (!bytes) {
      state.SkipWithError("no reply within 5 s");
      break;
    }
    auto decoded = ipc::decode(*bytes);
    benchmark::DoNotOptimize(decoded);
    samples.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    time += 0.02;
  }
  const Percentiles p = percentiles(samples);
  gRoundTrip[joints] = p;
  state.counters["median_us"] = p.median;
  state.counters["p99_us"] = p.p99;
}

void BM_CodecOnly(benchmark::State& state) {
  const long joints = state.range(0);
  std::vector<double> samples;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    auto frame = ipc::decode(ipc::encode(makeFrame(joints, 1.0)));
    ipc::Reply reply{1.0, std::vector<ipc::ProbePoint>(static_cast<std::size_t>(joints))};
    auto back = ipc::decode(ipc::encode(reply));
    benchmark::DoNotOptimize(frame);
    benchmark::DoNotOptimize(back);
    samples.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  const Percentiles p = percentiles(samples);
  gCodecOnly[joints] = p;
  state.counters["median_us"] = p.median;
  state.counters["p99_us"] = p.p99;
}

BENCHMARK(BM_FrameReplyRoundTrip)
    ->Arg(12)
    ->Arg(256)
    ->Iterations(5000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CodecOnly)->Arg(12)->Arg(256)->Iterations(5000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::string name = "bench-" + std::to_string(::getpid());
  const pid_t child = ::fork();
  if (child < 0) return 1;
  if (child == 0) serveReplies(name);
  int rc = 0;
  try {
    ipc::Channel client = ipc::Channel::openClient(name, kWait);
    gClient = &client;
    benchmark::RunSpecifiedBenchmarks();
    (void)client.send(ipc::encode(ipc::Bye{}), kWait);
    gClient = nullptr;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ipc: %s\n", e.what());
    rc = 1;
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) rc = 1;
  std::printf("\nframe -> reply between two processes (lock-free shared-memory queues), µs:\n");
  for (const auto& [joints, p] : gRoundTrip) {
    const Percentiles codec = gCodecOnly[joints];
    std::printf(
        "  %4ld joints: median %7.1f  p99 %7.1f   (codec alone: median %6.2f, %4.1f%% of it)\n",
        joints, p.median, p.p99, codec.median,
        p.median > 0.0 ? 100.0 * codec.median / p.median : 0.0);
  }
  benchmark::Shutdown();
  return rc;
}
