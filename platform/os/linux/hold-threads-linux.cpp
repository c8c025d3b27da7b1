// Holds every other thread of the process in a signal handler while a
// patchable pad of several instructions is rewritten (platform.h,
// WhileOtherThreadsHeld), and moves a thread stopped inside that pad to its
// end, so that no thread resumes in the middle of the new instruction.
//
// Why a signal: it is the one way a Linux process can stop its own threads
// and see where each one is. The signal (MOCKITNOW_HOLD_SIGNAL, by default
// SIGRTMAX - 2) is sent with rt_tgsigqueueinfo carrying the round number, so
// a signal that arrives after its round gave up is told apart and ignored.
// The handler blocks every other signal, waits (sched_yield) until the
// patcher releases the round and returns, the held threads one after
// another: it calls nothing that is not async-signal-safe. Threads that started after the process's task list was
// read are found by reading it again once the first ones are held (a held
// thread starts no thread). The patcher allocates nothing while threads are
// held (one of them may hold the allocator's lock).
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>

#include "MockItNow/internal/platform.h"
#include "MockItNow/src/session_internal.h"  // WaitUntil

namespace MockItNow {
namespace internal {
namespace {

std::atomic<int> g_round{0};     // the round being held (never 0 once one started)
std::atomic<int> g_released{0};  // rounds up to this one are over
std::atomic<int> g_arrived{0};   // threads of this round in the handler
std::atomic<int> g_left{0};      // threads of this round that left it
std::atomic<std::uintptr_t> g_skip_from{0}, g_skip_to{0};

int HoldSignal() {
  static const int sig = [] {
    const char* env = std::getenv("MOCKITNOW_HOLD_SIGNAL");
    const int n = env ? std::atoi(env) : 0;
    return n > 0 && n <= SIGRTMAX ? n : SIGRTMAX - 2;
  }();
  return sig;
}

// Every refusal reads "<why>, ...; nothing was changed. <remedy>".
std::string Refusal(const std::string& why, const char* remedy) {
  return why + ", which MockItNow needs to hold every other thread while it rewrites "
               "the function's pad of several NOPs; nothing was changed. " + remedy;
}
constexpr char kOtherSignal[] =
    "Set MOCKITNOW_HOLD_SIGNAL to a signal the program does not use";
constexpr char kBlockingThread[] =
    "Register before that thread starts, let it take the signal (MOCKITNOW_HOLD_SIGNAL "
    "picks another), or build the code under test so its pad is one instruction (clang "
    "on x86-64) or with -pg -mfentry";

bool InList(const int* list, int n, int tid) {
  for (int i = 0; i < n; ++i)
    if (list[i] == tid) return true;
  return false;
}

void OnHold(int, siginfo_t* info, void* ucontext) {
  const int saved_errno = errno;
  const int round = info->si_code == SI_QUEUE ? info->si_value.sival_int : 0;
  if (round != 0 && round == g_round.load(std::memory_order_acquire) &&
      g_released.load(std::memory_order_acquire) < round) {
    std::uintptr_t* pc = InterruptedPc(ucontext);
    const std::uintptr_t from = g_skip_from.load(std::memory_order_relaxed);
    const std::uintptr_t to = g_skip_to.load(std::memory_order_relaxed);
    if (*pc > from && *pc < to) *pc = to;  // part of the NOPs run: skip the rest
    const int ticket = g_arrived.fetch_add(1, std::memory_order_acq_rel);
    while (g_released.load(std::memory_order_acquire) < round) sched_yield();
    // One at a time, in the order they came (see BeforeHeldThreadResumes).
    while (g_left.load(std::memory_order_acquire) != ticket &&
           g_round.load(std::memory_order_acquire) == round)
      sched_yield();
    BeforeHeldThreadResumes();
    g_left.fetch_add(1, std::memory_order_release);
  }
  errno = saved_errno;
}

bool InstallHandler(std::string* error) {
  static bool installed = false;
  if (installed) {
    // Still ours? The program may have taken the signal since.
    struct sigaction now = {};
    if (sigaction(HoldSignal(), nullptr, &now) == 0 && (now.sa_flags & SA_SIGINFO) &&
        now.sa_sigaction == &OnHold)
      return true;
    *error = Refusal("signal " + std::to_string(HoldSignal()) + " has another handler now",
                     kOtherSignal);
    return false;
  }
  struct sigaction before = {};
  if (sigaction(HoldSignal(), nullptr, &before) == 0 &&
      ((before.sa_flags & SA_SIGINFO) ? before.sa_sigaction != nullptr
                                      : (before.sa_handler != SIG_DFL &&
                                         before.sa_handler != SIG_IGN))) {
    *error = Refusal("signal " + std::to_string(HoldSignal()) +
                         " already has a handler in this program",
                     kOtherSignal);
    return false;
  }
  struct sigaction sa = {};
  sa.sa_sigaction = &OnHold;
  sa.sa_flags = SA_SIGINFO | SA_RESTART;
  sigfillset(&sa.sa_mask);  // a held thread runs no other handler meanwhile
  if (sigaction(HoldSignal(), &sa, nullptr) != 0) {
    *error = std::string("sigaction(") + std::to_string(HoldSignal()) +
             ") failed: " + std::strerror(errno);
    return false;
  }
  installed = true;
  return true;
}

// The other threads' ids, into tids[0..max) (more than max: -1). Raw
// system calls and a buffer on the stack: it is also called while threads
// are held, and one of them may hold the allocator's lock.
int OtherThreads(int* tids, int max) {
  const int self = static_cast<int>(syscall(SYS_gettid));
  const int fd = static_cast<int>(syscall(SYS_open, "/proc/self/task", O_RDONLY | O_DIRECTORY));
  if (fd < 0) return 0;
  int n = 0;
  alignas(8) char buf[4096];
  for (;;) {
    const long got = syscall(SYS_getdents64, fd, buf, sizeof buf);
    if (got <= 0) break;
    for (long off = 0; off < got;) {
      struct Entry {
        unsigned long long ino;
        long long off;
        unsigned short reclen;
        unsigned char type;
        char name[1];
      };
      const auto* e = reinterpret_cast<const Entry*>(buf + off);
      off += e->reclen;
      int tid = 0;
      for (const char* c = e->name; *c >= '0' && *c <= '9'; ++c) tid = tid * 10 + (*c - '0');
      if (tid <= 0 || tid == self) continue;
      if (n == max) {
        n = -1;
        break;
      }
      tids[n++] = tid;
    }
    if (n < 0) break;
  }
  syscall(SYS_close, fd);
  return n;
}

// Whether thread `tid` blocks signal `sig` (its SigBlk line); its name and
// its state letter (R running or runnable, S/D asleep in the kernel, ...).
bool BlocksSignal(int tid, int sig, std::string* name, char* state) {
  const std::string dir = "/proc/self/task/" + std::to_string(tid) + "/";
  std::ifstream comm(dir + "comm");
  std::getline(comm, *name);
  std::ifstream status(dir + "status");
  bool blocks = false;
  *state = '?';
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("State:", 0) == 0) {
      const std::size_t at = line.find_first_not_of(" \t", 6);
      if (at != std::string::npos) *state = line[at];
    } else if (line.rfind("SigBlk:", 0) == 0) {
      const unsigned long long mask = std::strtoull(line.c_str() + 7, nullptr, 16);
      blocks = (mask >> (sig - 1)) & 1;
    }
  }
  return blocks;
}

bool Send(int tid, int round) {
  siginfo_t info = {};
  info.si_signo = HoldSignal();
  info.si_code = SI_QUEUE;
  info.si_pid = getpid();
  info.si_uid = getuid();
  info.si_value.sival_int = round;
  return syscall(SYS_rt_tgsigqueueinfo, getpid(), tid, HoldSignal(), &info) == 0;
}

std::chrono::milliseconds HoldTimeout() {
  const char* env = std::getenv("MOCKITNOW_HOLD_TIMEOUT_MS");
  const long ms = env ? std::strtol(env, nullptr, 10) : 0;
  return std::chrono::milliseconds(ms > 0 ? ms : 2000);
}

// The threads of one round (under WhileOtherThreadsHeld's mutex): static,
// since nothing may be allocated while threads are held.
constexpr int kMaxThreads = 4096;
struct Round {
  int tids[kMaxThreads];     // the other threads, as last listed
  int count;
  int sent[kMaxThreads];     // signalled this round
  int n_sent;
  int skipped[kMaxThreads];  // asleep with the signal blocked: left out
  int n_skipped;
};

// A thread that blocks the signal cannot be held. Asleep in the kernel (a
// helper thread that blocks every signal: qemu-user's, a runtime's) it is at
// a system call, not inside a pad, and is left out; running, it is waited
// for until it sleeps, else the write is refused.
bool LeaveOutBlocking(Round& r, std::chrono::steady_clock::time_point until,
                      std::string* error) {
  int kept = 0;
  for (int i = 0; i < r.count; ++i) {
    std::string name;
    char state;
    bool skip = false;
    while (BlocksSignal(r.tids[i], HoldSignal(), &name, &state)) {
      if (state != 'R') {
        skip = true;
        break;
      }
      if (std::chrono::steady_clock::now() > until) {
        *error = Refusal("thread " + std::to_string(r.tids[i]) + " (" + name +
                             ") blocks signal " + std::to_string(HoldSignal()) +
                             " and keeps running",
                         kBlockingThread);
        return false;
      }
      sched_yield();
    }
    if (!skip)
      r.tids[kept++] = r.tids[i];
    else
      r.skipped[r.n_skipped++] = r.tids[i];
  }
  r.count = kept;
  return true;
}

// Sends to every thread not sent to yet, until a reading of the task list
// finds none: every thread running code is then held. False if one did not
// arrive in its handler by `until`, or the threads could not be listed.
bool HoldAll(Round& r, int round, std::chrono::steady_clock::time_point until) {
  for (;;) {
    int more = 0;
    for (int i = 0; i < r.count; ++i) {
      if (InList(r.sent, r.n_sent, r.tids[i]) || r.n_sent == kMaxThreads) continue;
      if (Send(r.tids[i], round)) {  // else ESRCH: the thread has exited
        r.sent[r.n_sent++] = r.tids[i];
        ++more;
      }
    }
    const int expected = r.n_sent;
    if (!WaitUntil([&] { return g_arrived.load(std::memory_order_acquire) >= expected; },
                   until))
      return false;
    if (more == 0) return true;
    r.count = OtherThreads(r.tids, kMaxThreads);
    if (r.count < 0) return false;
    int kept = 0;  // the threads left out before stay out
    for (int i = 0; i < r.count; ++i)
      if (!InList(r.skipped, r.n_skipped, r.tids[i])) r.tids[kept++] = r.tids[i];
    r.count = kept;
  }
}

// Why a round did not hold every thread, asked once nothing is held: a
// thread that blocks the signal (its SigBlk; checked only now, as a thread
// still leaving the handler of the round before blocks it for an instant),
// else the time-out.
std::string WhyNotHeld(const Round& r, int arrived, std::chrono::milliseconds timeout) {
  for (int i = 0; i < r.n_sent; ++i) {
    std::string name;
    char state;
    if (BlocksSignal(r.sent[i], HoldSignal(), &name, &state)) {
      return Refusal("thread " + std::to_string(r.sent[i]) + " (" + name +
                         ") blocks signal " + std::to_string(HoldSignal()),
                     kBlockingThread);
    }
  }
  return Refusal(std::to_string(r.n_sent - arrived) + " of " + std::to_string(r.n_sent) +
                     " other threads did not stop within " + std::to_string(timeout.count()) +
                     " ms (signal " + std::to_string(HoldSignal()) + ")",
                 "MOCKITNOW_HOLD_TIMEOUT_MS sets the wait");
}

}  // namespace

bool WhileOtherThreadsHeld(const unsigned char* skip_from, const unsigned char* skip_to,
                           bool (*write)(void*), void* arg, std::string* error) {
  static std::mutex mutex;  // one round at a time
  std::lock_guard<std::mutex> lock(mutex);
  static Round r;
  r.n_sent = r.n_skipped = 0;
  r.count = OtherThreads(r.tids, kMaxThreads);
  if (r.count < 0) {
    *error = "the process has more than " + std::to_string(kMaxThreads) +
             " threads, too many to hold while the function's pad of several NOPs is "
             "rewritten";
    return false;
  }
  const auto timeout = HoldTimeout();
  const auto until = std::chrono::steady_clock::now() + timeout;
  if (!LeaveOutBlocking(r, until, error)) return false;
  if (r.count == 0) return write(arg);
  if (!InstallHandler(error)) return false;
  g_skip_from.store(reinterpret_cast<std::uintptr_t>(skip_from), std::memory_order_relaxed);
  g_skip_to.store(reinterpret_cast<std::uintptr_t>(skip_to), std::memory_order_relaxed);
  g_arrived.store(0, std::memory_order_relaxed);
  g_left.store(0, std::memory_order_relaxed);
  const int round = g_round.load(std::memory_order_relaxed) + 1;
  g_round.store(round, std::memory_order_release);
  const bool held = HoldAll(r, round, until);
  const bool ok = held && write(arg);
  const int arrived = g_arrived.load(std::memory_order_acquire);
  g_released.store(round, std::memory_order_release);
  // Wait for the held threads to leave, so that the next round's counters
  // start from zero (bounded: a thread that cannot run is not waited for).
  WaitUntil([&] { return g_left.load(std::memory_order_acquire) >= arrived; },
            std::chrono::steady_clock::now() + timeout);
  if (!held) *error = WhyNotHeld(r, arrived, timeout);
  return ok;
}

}  // namespace internal
}  // namespace MockItNow
