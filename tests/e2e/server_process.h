// File: server_process.h
// Starts the real bicameral-server binary on an ephemeral loopback port for
// a test, and stops it (SIGTERM, then SIGKILL after a bound) at the end.
#pragma once

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace bicameral::testing {

// Under a sanitizer (the tsan preset runs these tests) every loop runs 5-15
// times slower and every allocation costs more, gRPC's own calls included
// (a GetStats took 100 ms under TSan on an idle server just after a
// cancelled call): the time and memory bounds of the tests are Release
// targets, scaled there.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr double kSlowdown = 10;
#else
constexpr double kSlowdown = 1;
#endif

// The server binary under test: $BICAMERAL_SERVER_UNDER_TEST when set (to run
// the probes against another build, e.g. the one before a fix), else the one
// built with the tests.
inline std::string server_binary() {
  const char* other = std::getenv("BICAMERAL_SERVER_UNDER_TEST");
  return other && *other ? other : BICAMERAL_SERVER_BINARY;
}

class ServerProcess {
 public:
  // @param[in] stderr_file  where the server's log goes (empty: the test's stderr)
  explicit ServerProcess(const std::vector<std::string>& extra_args = {}, const std::string& stderr_file = "") {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      // A test process that dies (a failed assertion, a sanitizer halt) must
      // not leave its servers running, holding the test's output pipe open.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      dup2(out[1], STDOUT_FILENO);
      if (!stderr_file.empty()) {
        FILE* log = std::fopen(stderr_file.c_str(), "w");
        if (log) dup2(fileno(log), STDERR_FILENO);
      }
      close(out[0]);
      close(out[1]);
      std::vector<std::string> args = {server_binary(), "--listen", "127.0.0.1:0", "--threads", "2"};
      args.insert(args.end(), extra_args.begin(), extra_args.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[256];
    // The server prints "PORT n" once it listens; bounded by the pipe closing.
    while (f && std::fgets(line, sizeof line, f)) {
      if (std::sscanf(line, "PORT %d", &port_) == 1) break;
    }
    stdout_ = f;
  }

  ~ServerProcess() { stop(); }

  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  pid_t pid() const { return pid_; }

  // SIGTERM, wait up to `bound`, then SIGKILL. Returns the exit status.
  int stop(std::chrono::milliseconds bound = std::chrono::milliseconds(15000)) {
    if (pid_ <= 0) return exit_status_;
    kill(pid_, SIGTERM);
    const auto until = std::chrono::steady_clock::now() + bound;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
    if (stdout_) std::fclose(stdout_);
    stdout_ = nullptr;
    exit_status_ = status;
    return status;
  }

  // A line of /proc/PID/status in kB ("VmHWM": peak resident memory,
  // "VmRSS": now), or -1.
  long status_kb(const std::string& key) const {
    FILE* f = std::fopen(("/proc/" + std::to_string(pid_) + "/status").c_str(), "r");
    if (!f) return -1;
    char line[256];
    long kb = -1;
    while (std::fgets(line, sizeof line, f))
      if (std::string(line).rfind(key + ":", 0) == 0) kb = std::atol(line + key.size() + 1);
    std::fclose(f);
    return kb;
  }

  // True while the process runs.
  bool alive() const { return pid_ > 0 && kill(pid_, 0) == 0; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  FILE* stdout_ = nullptr;
  int exit_status_ = -1;
};

}  // namespace bicameral::testing
