#include "milp/child_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <stdexcept>

namespace tspcn::milp {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
void (*volatile g_stop_action)() = nullptr;

extern "C" void on_stop_request(int) {
  if (g_stop_requested) return;
  g_stop_requested = 1;
  if (g_stop_action) g_stop_action();
}

// Writes all of `bytes`; false if the pipe closed.
bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

[[noreturn]] void run_child(const std::function<std::string()>& work, const ChildLimits& limits,
                            int fd, pid_t parent) {
  // Ctrl-C at a terminal reaches the whole foreground process group: the child leaves it, and
  // the parent decides and relays the request as SIGUSR1.
  setpgid(0, 0);
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  struct sigaction action {};
  action.sa_handler = on_stop_request;
  sigemptyset(&action.sa_mask);
  sigaction(SIGUSR1, &action, nullptr);
  sigset_t usr1;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  pthread_sigmask(SIG_UNBLOCK, &usr1, nullptr);
  // A parent that dies takes the child with it.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(3);
#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer's shadow memory is far above any limit
  if (limits.memory_mb > 0.0) {
    const auto bytes = static_cast<rlim_t>(limits.memory_mb * 1024.0 * 1024.0);
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
#endif
  std::string message;
  try {
    message = work();
    message.insert(message.begin(), 'A');
  } catch (const std::bad_alloc&) {
    message = "Eout of memory";
  } catch (const std::exception& e) {
    message = e.what();
    message.insert(message.begin(), 'E');
  }
  std::fflush(stdout);  // the solver's own log, if it wrote one
  std::cout.flush();
  write_all(fd, message);
  ::close(fd);
  _exit(0);  // no destructors or exit handlers of the parent's objects
}

}  // namespace

bool stop_requested() {
  return g_stop_requested != 0;
}

void on_stop_request_also(void (*action)()) {
  g_stop_action = action;
}

ChildOutcome run_in_child(const std::function<std::string()>& work, const ChildLimits& limits) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(
        fmt::format("cannot start the solver process: {}", std::strerror(errno)));
  // Buffered output would otherwise be written twice, once by each process.
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  // SIGUSR1 stays blocked until the child has its handler (a request that came before would
  // otherwise kill it); the parent's own mask comes back after the fork.
  sigset_t usr1, saved;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &usr1, &saved);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(
        fmt::format("cannot start the solver process: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(work, limits, fds[1], parent);
  }
  ::close(fds[1]);
  const int fd = fds[0];

  ChildOutcome out;
  std::string bytes;
  bool killed = false;
  Clock::time_point asked_at;
  char buffer[1 << 16];
  while (true) {
    if (!out.asked) {
      const bool stop = limits.stop && limits.stop->load();
      if (stop || (limits.seconds > 0.0 && seconds_since(start) >= limits.seconds)) {
        ::kill(pid, SIGUSR1);
        out.asked = true;
        out.stopped = stop;
        asked_at = Clock::now();
      }
    } else if (!killed && seconds_since(asked_at) >= limits.grace) {
      ::kill(pid, SIGKILL);
      killed = true;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 20);
    if (ready < 0 && errno != EINTR) {  // cannot wait on the pipe: end the child, no answer
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    if (ready <= 0) continue;
    const ssize_t k = ::read(fd, buffer, sizeof buffer);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;  // end of file: the child closed its end or died
    bytes.append(buffer, static_cast<std::size_t>(k));
  }
  ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool answered =
      !bytes.empty() && bytes[0] == 'A' && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (killed || (out.asked && !answered)) {
    // Killed, or it died on the way out after the request (Bonmin can abort when its NLPs fail
    // at once): either way no answer, as the caller asked.
    out.end = ChildOutcome::End::killed;
  } else if (answered) {
    out.end = ChildOutcome::End::answered;
    out.answer = bytes.substr(1);
  } else {
    out.end = ChildOutcome::End::failed;
    if (!bytes.empty() && bytes[0] == 'E')
      out.failure = bytes.substr(1);
    else if (WIFSIGNALED(status))
      out.failure =
          fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    else
      out.failure = fmt::format("exited with status {} without an answer", WEXITSTATUS(status));
  }
  return out;
}

}  // namespace tspcn::milp
