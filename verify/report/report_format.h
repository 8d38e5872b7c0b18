// Number formatting shared by the report sections: significant digits, as the Markdown tables show them.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace rtb::report {

inline std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

inline double rms(const Eigen::VectorXd& v) { return v.size() ? std::sqrt(v.squaredNorm() / double(v.size())) : 0.0; }

}  // namespace rtb::report
