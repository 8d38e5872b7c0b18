// The textbook checks the main job reports (the same cases the tests in tests/bodies/ assert): truth-plant
// statics of validation structures against closed-form or series solutions, at the default validation
// resolution.
#pragma once
#include <string>
#include <vector>

namespace rtb::verify {

struct ValidationCase {
  std::string name;
  std::string reference;   // where the exact value comes from
  double computed = 0, exact = 0;   // [m]
  double rel_error = 0;
  double tolerance = 0;    // the bound the tests assert
  int dof = 0;
  bool passed() const { return std::abs(rel_error) <= tolerance; }
};

std::vector<ValidationCase> run_validation_suite();

}  // namespace rtb::verify
