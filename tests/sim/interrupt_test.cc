// The process-wide interrupt handler (src/sim/interrupt.h): SIGINT, SIGTERM and SIGHUP set the
// flag while a scope lives; the handlers before are restored when the last scope ends, whatever
// the order scopes end in and however many threads hold them; no scope clears another's flag.
#include "sim/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <condition_variable>
#include <csignal>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace stratosat {
namespace {

void TestHandler(int) {}

// the handler installed for sig now
void (*Current(int sig))(int) {
  struct sigaction sa;
  sigaction(sig, nullptr, &sa);
  return sa.sa_handler;
}

// the test's own handlers for the three signals (so a stray signal cannot kill the test runner),
// and SIG_DFL put back at the end
class InterruptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, TestHandler);
  }
  void TearDown() override {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
  }
};

TEST_F(InterruptTest, InstallsWhileAliveAndRestoresAfter) {
  {
    ScopedInterruptHandler scope;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) EXPECT_NE(Current(sig), TestHandler) << sig;
  }
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) EXPECT_EQ(Current(sig), TestHandler) << sig;
}

TEST_F(InterruptTest, EachSignalSetsTheFlagAndNamesItself) {
  const struct {
    int sig;
    const char* message;
  } cases[] = {{SIGINT, "interrupted by SIGINT"},
               {SIGTERM, "interrupted by SIGTERM"},
               {SIGHUP, "interrupted by SIGHUP"}};
  for (const auto& c : cases) {
    ScopedInterruptHandler scope;  // the first scope clears the flag of the last case
    EXPECT_FALSE(InterruptRequested());
    EXPECT_EQ(InterruptSignal(), 0);
    std::raise(c.sig);  // the handler has run when raise returns
    EXPECT_TRUE(InterruptRequested()) << c.sig;
    EXPECT_EQ(InterruptSignal(), c.sig);
    EXPECT_STREQ(InterruptMessage(), c.message);
  }
}

TEST_F(InterruptTest, LaterScopeDoesNotClearTheFlag) {
  ScopedInterruptHandler first;
  std::raise(SIGINT);
  {
    ScopedInterruptHandler second;  // a second run starting now must see the interrupt too
    EXPECT_TRUE(InterruptRequested());
  }
  EXPECT_TRUE(InterruptRequested());  // and ending it does not clear it for the first
}

TEST_F(InterruptTest, ScopesEndingInEitherOrderRestoreTheHandlers) {
  for (bool first_ends_first : {true, false}) {
    auto a = std::make_unique<ScopedInterruptHandler>();
    auto b = std::make_unique<ScopedInterruptHandler>();
    if (first_ends_first) {
      a.reset();
    } else {
      b.reset();
    }
    EXPECT_NE(Current(SIGINT), TestHandler) << "a run is still alive";
    a.reset();
    b.reset();
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) EXPECT_EQ(Current(sig), TestHandler) << sig;
  }
}

TEST_F(InterruptTest, ConcurrentRunsInThreadsBothSeeTheInterrupt) {
  // two runs in threads, overlapping: the signal arrives while both live; each must see it, the
  // one that ends first must not clear it for the other, and SIGINT is the test's again at the end
  std::mutex m;
  std::condition_variable cv;
  int alive = 0;
  bool raised = false, first_done = false;
  std::atomic<int> saw{0};
  auto run = [&](bool ends_first) {
    ScopedInterruptHandler scope;
    std::unique_lock<std::mutex> lock(m);
    ++alive;
    cv.notify_all();
    cv.wait(lock, [&] { return raised; });
    if (InterruptRequested()) ++saw;
    if (!ends_first) {
      // wait until the other run has ended, then look again
      cv.wait(lock, [&] { return first_done; });
      if (InterruptRequested()) ++saw;
    } else {
      first_done = true;
      lock.unlock();
      cv.notify_all();
    }
  };
  std::thread a(run, true), b(run, false);
  {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return alive == 2; });
    std::raise(SIGINT);
    raised = true;
  }
  cv.notify_all();
  a.join();
  b.join();
  EXPECT_EQ(saw.load(), 3);  // a once, b before and after a ended
  EXPECT_EQ(Current(SIGINT), TestHandler) << "SIGINT left to a run that has ended";
}

TEST_F(InterruptTest, ManyThreadsBeginningAndEndingLeaveTheHandlersAsTheyWere) {
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([] {
      for (int i = 0; i < 500; ++i) ScopedInterruptHandler scope;
    });
  }
  for (auto& t : threads) t.join();
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) EXPECT_EQ(Current(sig), TestHandler) << sig;
}

TEST_F(InterruptTest, SighupIgnoredByNohupStaysIgnored) {
  std::signal(SIGHUP, SIG_IGN);  // as nohup leaves it for the program
  {
    ScopedInterruptHandler scope;
    EXPECT_EQ(Current(SIGHUP), SIG_IGN);
    std::raise(SIGHUP);
    EXPECT_FALSE(InterruptRequested()) << "a nohup run stopped by its terminal closing";
  }
  EXPECT_EQ(Current(SIGHUP), SIG_IGN);
}

TEST_F(InterruptTest, IgnoredSigintIsStillCaught) {
  // a shell script's background job starts with SIGINT ignored; `kill -INT` must still end it
  std::signal(SIGINT, SIG_IGN);
  {
    ScopedInterruptHandler scope;
    EXPECT_NE(Current(SIGINT), SIG_IGN);
    std::raise(SIGINT);
    EXPECT_TRUE(InterruptRequested());
  }
  EXPECT_EQ(Current(SIGINT), SIG_IGN);  // as it was before
}

TEST_F(InterruptTest, SignalPendingWhileBlockedIsHandledWhenUnblocked) {
  // a signal that arrived while the parent had it blocked (the mask is inherited across exec)
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, &old);
  std::raise(SIGTERM);  // pending, not delivered
  {
    ScopedInterruptHandler scope;
    EXPECT_FALSE(InterruptRequested());
    UnblockInterruptSignals();  // a pending unblocked signal is delivered before this returns
    EXPECT_TRUE(InterruptRequested());
    EXPECT_EQ(InterruptSignal(), SIGTERM);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

}  // namespace
}  // namespace stratosat
