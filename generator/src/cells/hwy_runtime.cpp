// Highway's run-time target choice, defined here instead of linking Debian's
// libhwy.so.1. That library's constructor calibrates a benchmark timer
// (hwy::platform::TimerResolution) in every process that loads it: measured
// with `perf stat -r 200` on an empty main(), 3.8 ms of CPU and 14 ms of wall
// time added to every glassgen run, most of a 10-cell window. HWY_DYNAMIC_DISPATCH
// needs only GetChosenTarget and SupportedTargets (the tests and
// fast_cells_bench pin targets with SetSupportedTargetsForTest), so glassgen
// links Highway's headers alone and answers those calls from CPUID here.
//
// The state below is process-wide because Highway's API is (one chosen
// target per process, set on the first dispatch); it is atomic.
#include <atomic>
#include <cstdint>

#include "hwy/targets.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace hwy {
namespace {

std::atomic<int64_t> pinned_for_test{0};  // SetSupportedTargetsForTest; 0: none
std::atomic<int64_t> disabled{0};         // DisableTargets

#if defined(__x86_64__) || defined(__i386__)
struct Cpuid {
  uint32_t a = 0, b = 0, c = 0, d = 0;
  Cpuid(uint32_t leaf, uint32_t max_leaf) {
    if (leaf <= max_leaf) __cpuid_count(leaf, 0, a, b, c, d);
  }
};

bool Bits(uint32_t reg, std::initializer_list<int> bits) {
  for (int k : bits)
    if (!((reg >> k) & 1u)) return false;
  return true;
}

// Each target is reported only when the CPU has every feature its code is
// compiled with (HWY_TARGET_STR in hwy/ops/set_macros-inl.h, plus LZCNT and
// AVX512CD as libhwy requires) and the OS saves the registers it uses (XCR0).
// Targets this file does not know (AVX3_DL and later) are never reported, so
// never chosen: the AVX3 code runs there instead.
int64_t DetectTargets() {
  int64_t t = HWY_SCALAR | HWY_EMU128;
  uint32_t max_leaf = 0, unused = 0;
  __cpuid(0, max_leaf, unused, unused, unused);
  uint32_t max_ext = 0;
  __cpuid(0x80000000u, max_ext, unused, unused, unused);
  const Cpuid l1(1, max_leaf), l7(7, max_leaf), ext(0x80000001u, max_ext);
  uint32_t xcr0 = 0, xcr0_hi = 0;
  if (Bits(l1.c, {27})) __asm__ volatile("xgetbv" : "=a"(xcr0), "=d"(xcr0_hi) : "c"(0));  // OSXSAVE
  const bool ssse3 = Bits(l1.d, {25, 26}) && Bits(l1.c, {0, 9});
  const bool sse4 = ssse3 && Bits(l1.c, {1, 19, 20, 25});  // PCLMUL, SSE4.1, SSE4.2, AES
  const bool avx2 = sse4 && (xcr0 & 0x6) == 0x6 && Bits(l1.c, {12, 28, 29}) &&  // FMA, AVX, F16C
                    Bits(l7.b, {3, 5, 8}) && Bits(ext.c, {5});                  // BMI, AVX2, BMI2; LZCNT
  const bool avx3 = avx2 && (xcr0 & 0xe6) == 0xe6 && Bits(l7.b, {16, 17, 28, 30, 31});  // F DQ CD BW VL
  if (ssse3) t |= HWY_SSSE3;
  if (sse4) t |= HWY_SSE4;
  if (avx2) t |= HWY_AVX2;
  if (avx3) t |= HWY_AVX3;
  return t;
}
#else
int64_t DetectTargets() { return HWY_SCALAR | HWY_EMU128 | HWY_ENABLED_BASELINE; }
#endif

}  // namespace

HWY_DLLEXPORT ChosenTarget& GetChosenTarget() {
  static ChosenTarget chosen;  // lock-free atomic mask, Highway's own design
  return chosen;
}

HWY_DLLEXPORT int64_t SupportedTargets() {
  int64_t t = pinned_for_test.load();
  if (t == 0) {
    static const int64_t detected = DetectTargets();  // CPUID once, thread-safe
    t = detected & ~disabled.load();
    if (t == 0) t = HWY_STATIC_TARGET;
  }
  GetChosenTarget().Update(t);
  return t;
}

// Both take effect at the next HWY_DYNAMIC_DISPATCH, which re-chooses.
HWY_DLLEXPORT void DisableTargets(int64_t targets) {
  disabled.store(targets);
  GetChosenTarget().DeInit();
}

HWY_DLLEXPORT void SetSupportedTargetsForTest(int64_t targets) {
  pinned_for_test.store(targets);
  GetChosenTarget().DeInit();
}

}  // namespace hwy
