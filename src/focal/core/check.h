#pragma once
// Programmer-error checks: print the failed condition and values, then abort.
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace focal::detail {
[[noreturn]] inline void check_failed(const char* expr, const char* file, int line, const std::string& values = {}) {
  std::fprintf(stderr, "%s:%d: FOCAL_CHECK failed: %s %s\n", file, line, expr, values.c_str());
  std::abort();
}
template <class A, class B> std::string values_of(const A& a, const B& b) {
  std::ostringstream s;
  s << "(" << a << " vs " << b << ")";
  return s.str();
}
} // namespace focal::detail

#define FOCAL_CHECK(x)                                                                                                 \
  do {                                                                                                                 \
    if (!(x)) ::focal::detail::check_failed(#x, __FILE__, __LINE__);                                                   \
  } while (0)
#define FOCAL_CHECK_EQ(a, b)                                                                                           \
  do {                                                                                                                 \
    if (!((a) == (b)))                                                                                                 \
      ::focal::detail::check_failed(#a " == " #b, __FILE__, __LINE__, ::focal::detail::values_of((a), (b)));           \
  } while (0)
#ifdef NDEBUG
#define FOCAL_DCHECK(x) ((void)0)
#else
#define FOCAL_DCHECK(x) FOCAL_CHECK(x)
#endif
