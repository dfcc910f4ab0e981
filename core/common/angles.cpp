#include "core/common/angles.h"

namespace skillscope {

double wrap_angle_slow(double a) {
  a = std::remainder(a, kTwoPi);  // in [-pi, pi], exact
  return a <= -kPi ? a + kTwoPi : a;
}

}  // namespace skillscope
