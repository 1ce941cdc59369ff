// Runs a solver call in a forked child process, so that a deadline or a stop request holds even
// while the solver is inside a step that never looks at the clock (CBC's preprocessing, a long
// root LP). Internal.
//
// The parent waits on a pipe. When the deadline passes or the stop flag is set it asks the child
// to finish (SIGUSR1: the child's solver sees `stop_requested()` and ends at its next check with
// its best answer); a child that has not answered `grace` seconds later is killed.
#pragma once

#include <atomic>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace tspcn::milp {

struct ChildLimits {
  double seconds = 0.0;                     ///< ask the child to stop after this (<= 0: never)
  const std::atomic<bool>* stop = nullptr;  ///< ask the child to stop once this is set
  double grace = 0.5;                       ///< seconds from the request to the kill
  /// Address-space limit of the child (<= 0: none; not applied in an AddressSanitizer build).
  double memory_mb = 0.0;
};

struct ChildOutcome {
  enum class End {
    answered,  ///< the child wrote its answer and exited
    killed,    ///< asked to stop, it did not answer within the grace period (or died)
    failed     ///< it exited or died without an answer (`failure` says how)
  };
  End end = End::failed;
  std::string answer;    ///< the bytes the child returned
  bool asked = false;    ///< the parent asked the child to stop (deadline or stop flag)
  bool stopped = false;  ///< ... because the stop flag was set
  std::string failure;
};

/// Runs `work` in a child process; its return value comes back as `answer`. An exception in the
/// child comes back as a `failed` outcome with the exception's text.
ChildOutcome run_in_child(const std::function<std::string()>& work, const ChildLimits& limits);

/// The bytes of a child's answer: plain values and vectors of them, in the order written.
class AnswerWriter {
 public:
  template <typename T>
  AnswerWriter& put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  template <typename T>
  AnswerWriter& put_all(const std::vector<T>& v) {
    put(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
    return *this;
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads what AnswerWriter wrote; a short or malformed answer throws, naming `who`.
class AnswerReader {
 public:
  AnswerReader(const std::string& bytes, std::string who) : bytes_(bytes), who_(std::move(who)) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    copy(&v, sizeof v);
    return v;
  }
  template <typename T>
  std::vector<T> get_all() {
    const auto n = get<std::size_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error(who_ + ": bad answer");
    std::vector<T> v(n);
    copy(v.data(), sizeof(T) * n);
    return v;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void copy(void* to, std::size_t size) {
    if (size > bytes_.size() - at_) throw std::runtime_error(who_ + ": short answer");
    if (size == 0) return;  // an empty vector's data() may be null, which memcpy must not get
    std::memcpy(to, bytes_.data() + at_, size);
    at_ += size;
  }
  const std::string& bytes_;
  std::string who_;
  std::size_t at_ = 0;
};

/// In the child: the parent has asked it to stop.
bool stop_requested();

/// In the child: `action` also runs (in the signal handler, once) when the request comes, for a
/// solver that stops on a signal of its own. It must be async-signal-safe.
void on_stop_request_also(void (*action)());

}  // namespace tspcn::milp
