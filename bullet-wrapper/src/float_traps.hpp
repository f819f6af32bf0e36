// float_traps.hpp -- masking the caller's floating point traps while Bullet, assimp or Mesa compute.
#ifndef CXB_FLOAT_TRAPS_HPP
#define CXB_FLOAT_TRAPS_HPP

#if defined(__x86_64__)
#include <xmmintrin.h>
#else
#include <fenv.h>
#endif

namespace cxb {

// Callers such as SBCL run with traps on invalid operations, division by zero
// and overflow enabled, while Bullet, assimp and Mesa compute with infinities
// and NaNs on purpose; a trap inside them would unwind through C++ frames.
// While one of these lives, every trap is masked; on leaving, the caller's
// modes come back and the exceptions raised meanwhile are forgotten.
class MaskedFloatTraps {
 public:
  MaskedFloatTraps() {
#if defined(__x86_64__)
    sse_ = _mm_getcsr();
    asm volatile("fnstcw %0" : "=m"(x87_));
    unsigned short masked = x87_ | 0x3F;
    asm volatile("fldcw %0" : : "m"(masked));
    _mm_setcsr(sse_ | 0x1F80);
#else
    feholdexcept(&environment_);
#endif
  }

  ~MaskedFloatTraps() {
#if defined(__x86_64__)
    asm volatile("fnclex");
    asm volatile("fldcw %0" : : "m"(x87_));
    _mm_setcsr(sse_);
#else
    fesetenv(&environment_);
#endif
  }

  MaskedFloatTraps(const MaskedFloatTraps &) = delete;
  MaskedFloatTraps &operator=(const MaskedFloatTraps &) = delete;

 private:
#if defined(__x86_64__)
  unsigned int sse_;
  unsigned short x87_;
#else
  fenv_t environment_;
#endif
};

}  // namespace cxb

#endif  // CXB_FLOAT_TRAPS_HPP
