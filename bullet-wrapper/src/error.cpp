// error.cpp -- the per-thread last error message, status names and the API version.
#include "error.hpp"

#include <cstdio>

#include "handles.hpp"

namespace cxb {

std::atomic<int64_t> live_object_count{0};

namespace {
thread_local std::string last_error_message;
}

cxb_status fail(cxb_status status, const char *format, ...) {
  char buffer[2048];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, sizeof buffer, format, arguments);
  va_end(arguments);
  last_error_message = buffer;
  return status;
}

}  // namespace cxb

extern "C" {

CXB_API const char *cxb_last_error_message(void) {
  return cxb::last_error_message.c_str();
}

CXB_API const char *cxb_status_name(cxb_status status) {
  switch (status) {
    case CXB_OK: return "CXB_OK";
    case CXB_INVALID_HANDLE: return "CXB_INVALID_HANDLE";
    case CXB_INVALID_ARGUMENT: return "CXB_INVALID_ARGUMENT";
    case CXB_FILE_ERROR: return "CXB_FILE_ERROR";
    case CXB_PARSE_ERROR: return "CXB_PARSE_ERROR";
    case CXB_NOT_FOUND: return "CXB_NOT_FOUND";
    case CXB_RENDER_ERROR: return "CXB_RENDER_ERROR";
    case CXB_INTERNAL_ERROR: return "CXB_INTERNAL_ERROR";
    default: return "CXB_UNKNOWN_STATUS";
  }
}

CXB_API int32_t cxb_api_version(void) { return 1; }

CXB_API cxb_status cxb_live_object_count(int64_t *out_count) {
  if (!out_count) return cxb::fail(CXB_INVALID_ARGUMENT, "cxb_live_object_count: out_count is null");
  *out_count = cxb::live_object_count.load();
  return CXB_OK;
}

}  // extern "C"
