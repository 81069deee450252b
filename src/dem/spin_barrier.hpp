// A barrier for the threads of one OpenMP region that steps the DEM: a DEM
// step of a few thousand spheres takes tens of microseconds, so threads wait
// for each other for about a microsecond at a time, and a barrier that spins
// is the fastest. But on a machine shared with other jobs a thread may lose
// its core in the middle of a step; a barrier that only spins (GOMP with
// OMP_WAIT_POLICY=active) then keeps its own core busy while the late thread
// waits in a run queue, and a 2-thread run collapses to a fraction of the
// 1-thread speed. This one spins for a bounded time (a few step lengths) and
// then sleeps on a futex (std::atomic::wait): the core falls idle, and the
// kernel moves the late thread onto it at once. So it is fast when the
// machine is quiet and degrades gently when it is not, whatever
// OMP_WAIT_POLICY says.
//
// Centralised, sense-reversing: the last thread to arrive resets the count
// and bumps the generation; the others wait for the generation to change.
// The acquire/release pairs make every write before the barrier visible to
// every thread after it.
#pragma once
#include <atomic>

namespace laden::dem {

// A hint to the core that this thread spins: x86 pause, Arm yield, else nothing.
inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__) || defined(__arm__)
  __asm__ __volatile__("yield");
#endif
}

class SpinBarrier {
 public:
  explicit SpinBarrier(int threads) : threads_(threads) {}

  void wait() {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      generation_.notify_all();
      return;
    }
    for (int spins = 0; spins < spin_limit; ++spins) {
      if (generation_.load(std::memory_order_acquire) != generation) return;
      pause();
    }
    while (generation_.load(std::memory_order_acquire) == generation)
      generation_.wait(generation, std::memory_order_acquire);
  }

 private:
  static constexpr int spin_limit = 200;  // checks 25 ns apart (one pause on Zen 5): 5 microseconds
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  int threads_;
};

}  // namespace laden::dem
