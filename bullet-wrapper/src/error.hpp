// error.hpp -- failing with a status and a message, and keeping exceptions inside.
#ifndef CXB_ERROR_HPP
#define CXB_ERROR_HPP

#include <cstdarg>
#include <exception>
#include <string>

#include "cram_xform_bullet.h"

namespace cxb {

// Records MESSAGE (printf-style) as the calling thread's last error; returns STATUS.
cxb_status fail(cxb_status status, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

// Runs BODY, a callable returning cxb_status, and turns any exception it throws
// into CXB_INTERNAL_ERROR with the exception's message, prefixed by WHERE.
template <typename Body>
cxb_status guarded(const char *where, Body &&body) noexcept {
  try {
    return body();
  } catch (const std::exception &error) {
    return fail(CXB_INTERNAL_ERROR, "%s: %s", where, error.what());
  } catch (...) {
    return fail(CXB_INTERNAL_ERROR, "%s: unknown C++ exception", where);
  }
}

}  // namespace cxb

#endif  // CXB_ERROR_HPP
