#pragma once
// The tests' child processes. ChildProcess: the handjog binary (or any program)
// run as a child of the test, its stdout and stderr on one pipe. ForkedChild: a
// function of the test run in a forked copy of it. RunCommand: a shell command run
// to its end, its output captured. The destructors SIGKILL and reap a child that is
// still running, so a failing test (an ASSERT returning early) never leaves one
// behind. Every wait has a deadline: In(s). For the end-to-end tests (built with
// HANDJOG_BINARY): Handjog(args) runs the binary under test, and InProcessTcpMm
// where a trace leaves the in-process twin's TCP, the reference a robot side over a
// link must reach; LastTcpMm reads a robot side's own last `tcp [x y z] mm`.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/files.h"

extern char** environ;

namespace handjog::testing {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts `program` with `args` (argv[1..]); throws std::runtime_error if it cannot.
  ChildProcess(const std::string& program, const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2: " + Errno());
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
    std::vector<std::string> argv_text{program};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(fds[0]);
      throw std::runtime_error("cannot start " + program + ": " + std::strerror(rc));
    }
    out_fd_ = fds[0];
  }

  ~ChildProcess() {
    if (running()) Kill(SIGKILL);
    if (out_fd_ >= 0) ::close(out_fd_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !reaped_; }

  // Everything the child wrote so far (reads what is there without blocking).
  const std::string& output() {
    Drain(Clock::now());
    return output_;
  }

  // Reads until a line containing `needle` has been written, the child closes its
  // output or `deadline` passes; returns that line (without the newline) or "".
  std::string WaitForLine(const std::string& needle, Clock::time_point deadline) {
    for (;;) {
      std::size_t from = 0;
      for (std::size_t nl; (nl = output_.find('\n', from)) != std::string::npos; from = nl + 1) {
        const std::string line = output_.substr(from, nl - from);
        if (line.find(needle) != std::string::npos) return line;
      }
      if (!ReadSome(deadline)) return "";
    }
  }

  // Sends `signal` and reaps the child; returns its wait status.
  int Kill(int signal) {
    if (!running()) return status_;
    ::kill(pid_, signal);
    return Wait(Clock::now() + std::chrono::seconds(10));
  }

  // Waits for the child to exit (reading its output meanwhile) until `deadline`,
  // then SIGKILLs it. Returns the wait status.
  int Wait(Clock::time_point deadline) {
    while (running()) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        status_ = st;
        break;
      }
      if (Clock::now() >= deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &st, 0);
        reaped_ = true;
        status_ = st;
        timed_out_ = true;
        break;
      }
      if (!ReadSome(std::min(deadline, Clock::now() + std::chrono::milliseconds(20))) && eof_)
        ::usleep(5000);
    }
    Drain(Clock::now());
    return status_;
  }

  // The exit code after Wait, or -1 for a child that was killed or timed out.
  int exit_code() const {
    return reaped_ && !timed_out_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  bool timed_out() const { return timed_out_; }

 private:
  static std::string Errno() { return std::strerror(errno); }

  // waits until `until` for output; reads one chunk of it. Returns whether it read.
  bool ReadSome(Clock::time_point until) {
    for (;;) {
      if (eof_) return false;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      pollfd p{out_fd_, POLLIN, 0};
      const int n = ::poll(&p, 1, static_cast<int>(std::max<long>(0, left.count())));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      char buf[4096];
      const ssize_t got = ::read(out_fd_, buf, sizeof buf);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        eof_ = true;
        return false;
      }
      output_.append(buf, static_cast<std::size_t>(got));
      return true;
    }
  }

  // reads what arrives until `until`, and at least everything there now
  void Drain(Clock::time_point until) {
    while (ReadSome(until)) {
    }
  }

  pid_t pid_ = -1;
  int out_fd_ = -1;
  bool reaped_ = false;
  bool timed_out_ = false;
  bool eof_ = false;
  int status_ = 0;
  std::string output_;
};

// A function run in a forked child of the test (fork before the test starts any
// thread). The child runs `body` and exits with 0 when it returns, 1 when it
// throws; the destructor SIGKILLs and reaps a child still running.
class ForkedChild {
 public:
  // Throws std::runtime_error when fork fails.
  explicit ForkedChild(const std::function<void()>& body) {
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
    if (pid_ == 0) {
      int code = 0;
      try {
        body();
      } catch (...) {
        code = 1;
      }
      ::_exit(code);
    }
  }
  ~ForkedChild() { Kill(SIGKILL); }
  ForkedChild(const ForkedChild&) = delete;
  ForkedChild& operator=(const ForkedChild&) = delete;

  pid_t pid() const { return pid_; }
  // Sends `signal` and returns at once (Kill reaps).
  void Signal(int signal) {
    if (pid_ > 0 && !reaped_) ::kill(pid_, signal);
  }
  // Sends `signal` and reaps the child; returns its wait status.
  int Kill(int signal) {
    if (pid_ <= 0 || reaped_) return status_;
    ::kill(pid_, signal);
    ::waitpid(pid_, &status_, 0);
    reaped_ = true;
    return status_;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

// The deadline `s` seconds from now (for ChildProcess::WaitForLine and Wait).
inline ChildProcess::Clock::time_point In(double s) {
  using Clock = ChildProcess::Clock;
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// Waits up to timeout_s for `c` to end (SIGKILL after) and returns its exit code
// (-1 when it was killed or timed out).
inline int ExitCode(ChildProcess& c, double timeout_s) {
  c.Wait(In(timeout_s));
  return c.exit_code();
}

// The last `tcp [x y z] mm` in `text` (a robot side's final line), NaN when none.
inline std::array<double, 3> LastTcpMm(const std::string& text) {
  const std::regex re(R"(tcp \[(-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\] mm)");
  std::array<double, 3> p{NAN, NAN, NAN};
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    p = {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])};
  return p;
}

// A run.json's tcp_mm (the twin's or the robot mirror's TCP at the end, mm).
inline std::array<double, 3> TcpMmOf(const nlohmann::json& run) {
  return {run["tcp_mm"][0].get<double>(), run["tcp_mm"][1].get<double>(), run["tcp_mm"][2].get<double>()};
}

#ifdef HANDJOG_BINARY
// The handjog binary under test, with `args` (argv[1..]).
inline ChildProcess Handjog(const std::vector<std::string>& args) { return ChildProcess(HANDJOG_BINARY, args); }

// `handjog run --input INPUT --backend sim`: where the in-process twin's TCP ends
// (mm, its run.json). A failed run is a test failure, and NaN.
inline std::array<double, 3> InProcessTcpMm(const std::string& input) {
  const std::filesystem::path dir = TempDir("in_process");
  ChildProcess run = Handjog({"run", "--input", input, "--backend", "sim", "--out", dir.string()});
  const int code = ExitCode(run, 60.0);
  if (code != 0) {
    ADD_FAILURE() << "the in-process run exited " << code << "\n" << run.output();
    return {NAN, NAN, NAN};
  }
  return TcpMmOf(ReadJson(dir / "run.json"));
}
#endif

struct CommandResult {
  int exit_code = -1;   // -1: killed by a signal, or the shell could not start
  std::string output;   // what it wrote to stdout (add 2>&1 to the command for stderr)
};

// Runs a shell command (sh -c) to its end.
inline CommandResult RunCommand(const std::string& command) {
  CommandResult r;
  std::FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace handjog::testing
