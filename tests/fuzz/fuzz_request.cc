// libFuzzer: the whole request path from raw bytes, as the server runs it:
// parse (protobuf) -> request_from_proto (limits, shapes) -> prepare_surface
// -> mesh_face for every face, on a worker thread, under a short deadline.
// Any status is an answer. A finding is a crash, an inverted element (a
// mesher bug, an Internal status), or a worker still busy 1 s after the
// deadline: every loop that can be long must poll the cancel token. At exit
// it prints the worst overrun past the deadline over the runs it made, in
// wall time and in the worker's CPU time (run the corpus alone with -runs=0
// and BICAMERAL_FUZZ_DEADLINES_MS for that figure over the corpus).
#include <pthread.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "api/convert.h"
#include "core/pipeline/mesh_face.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kMostOverrun = std::chrono::seconds(1);

// Wall time is what the issue bounds; the worker's CPU time past the
// deadline is the same figure free of the machine's load.
double worst_overrun_s = 0, worst_overrun_cpu_s = 0;
std::size_t runs = 0, past_deadline = 0;

void print_worst() {
  std::fprintf(stderr,
               "fuzz_request: %zu runs to an answer or the deadline, %zu ended past the deadline; worst overrun "
               "%.3f s wall, %.3f s of the worker's CPU\n",
               runs, past_deadline, worst_overrun_s, worst_overrun_cpu_s);
}

double cpu_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The deadlines of an input: 25, 100 or 400 ms by a hash of its bytes, so
// that fuzzing stops requests in every stage (prepare_surface early, the face
// jobs later); BICAMERAL_FUZZ_DEADLINES_MS="25,100,400,1600" runs every input
// at each of those instead (to measure the corpus's overruns).
std::vector<int> deadlines_ms(const std::uint8_t* data, std::size_t size) {
  static const std::vector<int> fixed = [] {
    std::vector<int> out;
    if (const char* list = std::getenv("BICAMERAL_FUZZ_DEADLINES_MS"))
      for (const char* p = list; *p;) {
        char* end = nullptr;
        const long ms = std::strtol(p, &end, 10);
        if (end == p) break;
        if (ms > 0) out.push_back(static_cast<int>(ms));
        p = *end == ',' ? end + 1 : end;
      }
    return out;
  }();
  if (!fixed.empty()) return fixed;
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return {25 << (2 * (h % 3))};
}

// The worker: what one server call does, to the first error.
void run(const bicameral::CoreRequest& core, const bicameral::CancelToken& cancel) {
  bicameral::PipelineLimits limits;
  limits.max_input_triangles = 20000;
  limits.max_output_elements = 5000000;  // the deadline bounds the work, not the budget
  const bicameral::FaceJob* job = core.face_job ? &*core.face_job : nullptr;
  auto prepared = bicameral::prepare_surface(core.surface, core.sizing, core.options, limits, &cancel, job);
  if (!prepared.ok()) return;
  for (int g : (*prepared)->groups_to_mesh) {
    auto faces = bicameral::mesh_group(**prepared, g, &cancel);
    if (bicameral::fuzz::inverted(faces)) {
      std::fprintf(stderr, "fuzz_request: %s\n", faces.ok() ? "an inverted element" : faces.status().ToString().c_str());
      __builtin_trap();
    }
    if (!faces.ok()) return;
  }
}

// Runs the request on a worker thread; traps if the worker is still busy
// kMostOverrun after the deadline.
void run_with_deadline(const bicameral::CoreRequest& core, std::chrono::milliseconds budget) {
  const auto deadline = Clock::now() + budget;
  const bicameral::CancelToken cancel(deadline);
  std::mutex mutex;
  std::condition_variable idle;
  bool done = false;
  Clock::time_point ended;
  double ended_cpu = 0, deadline_cpu = 0;
  std::thread worker([&] {
    run(core, cancel);
    const double cpu = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    ended = Clock::now();
    ended_cpu = cpu;
    idle.notify_one();
  });
  {
    std::unique_lock<std::mutex> lock(mutex);
    if (!idle.wait_until(lock, deadline, [&] { return done; })) {
      // Not joined yet, so the thread's clock is still valid.
      clockid_t clock;
      if (pthread_getcpuclockid(worker.native_handle(), &clock) == 0) deadline_cpu = cpu_seconds(clock);
    }
    if (!idle.wait_until(lock, deadline + kMostOverrun, [&] { return done; })) {
      std::fprintf(stderr, "fuzz_request: the worker is still busy 1 s after a deadline of %lld ms\n",
                   static_cast<long long>(budget.count()));
      // libFuzzer's handler prints the stack of the thread the signal hits:
      // the worker's, where the loop that does not poll is.
      pthread_kill(worker.native_handle(), SIGABRT);
      std::this_thread::sleep_for(std::chrono::seconds(10));
      __builtin_trap();
    }
  }
  worker.join();
  ++runs;
  if (ended > deadline) {
    ++past_deadline;
    worst_overrun_s = std::max(worst_overrun_s, std::chrono::duration<double>(ended - deadline).count());
    if (deadline_cpu > 0) worst_overrun_cpu_s = std::max(worst_overrun_cpu_s, ended_cpu - deadline_cpu);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::atexit(print_worst);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::v1::MeshRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  bicameral::RequestLimits limits;
  limits.surface.max_triangles = 20000;
  limits.surface.max_nodes = 20000;
  auto core = bicameral::request_from_proto(request, limits);
  if (!core.ok()) return 0;
  for (int ms : deadlines_ms(data, size)) run_with_deadline(*core, std::chrono::milliseconds(ms));
  return 0;
}
