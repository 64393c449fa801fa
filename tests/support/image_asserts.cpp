#include "support/image_asserts.h"

#include <focal/frame/metrics.h>

namespace focal::test {
namespace {

::testing::AssertionResult at_least(const char* what, const char* unit, const char* a_expr, const char* b_expr,
                                    const char* min_expr, double value, double min) {
  if (value >= min) return ::testing::AssertionSuccess() << what << " = " << value << unit;
  return ::testing::AssertionFailure() << what << "(" << a_expr << ", " << b_expr << ") = " << value << unit
                                       << ", expected at least " << min_expr << " = " << min << unit;
}

} // namespace

::testing::AssertionResult psnr_at_least(const char* a_expr, const char* b_expr, const char* min_expr, const Image& a,
                                         const Image& b, double min_db) {
  if (a.width != b.width || a.height != b.height)
    return ::testing::AssertionFailure() << a_expr << " is " << a.width << "x" << a.height << " but " << b_expr
                                         << " is " << b.width << "x" << b.height;
  return at_least("PSNR", " dB", a_expr, b_expr, min_expr, psnr_db(a, b), min_db);
}

::testing::AssertionResult ssim_at_least(const char* a_expr, const char* b_expr, const char* min_expr, const Image& a,
                                         const Image& b, double min_ssim) {
  if (a.width != b.width || a.height != b.height)
    return ::testing::AssertionFailure() << a_expr << " is " << a.width << "x" << a.height << " but " << b_expr
                                         << " is " << b.width << "x" << b.height;
  return at_least("SSIM", "", a_expr, b_expr, min_expr, ssim(a, b), min_ssim);
}

} // namespace focal::test
