// The default antenna against every figure the source paper prints about its lower-left plate
// (verify/paper/paper_calibration.h, docs/paper-calibration.md). The bounds are the calibration requirement: RTB's
// truth plant is an independent model of the structure the paper describes in words (its geometry, laminates,
// truss and stacks are partly unstated), so agreement within a factor 1.5 is what a calibrated model can claim;
// the adjustment must reach the paper's own figures (84.3 % at the nodes, 54 % over the panel, 5-8 steps) or
// better, with the description's stacks and no clipped command.
#include <gtest/gtest.h>

#include "bodies/structure_model.h"
#include "core/spec_json.h"
#include "verify/paper/paper_calibration.h"

namespace rtb::verify {
namespace {

class DefaultAntennaCalibration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plant_ = new bodies::TruthPlant(bodies::build_structure_model(default_antenna_spec()));
    solver_ = new bodies::StaticSolver(*plant_);
    calibration_ = new PaperCalibration(paper_calibration(*plant_, *solver_, "lower_left", 5));
    std::printf("%s", calibration_markdown(*calibration_).c_str());
  }
  static void TearDownTestSuite() {
    delete calibration_;
    delete solver_;
    delete plant_;
  }
  static double ratio(const std::string& figure) { return calibration_->row(figure).ratio(); }
  static double rtb(const std::string& figure) { return calibration_->row(figure).rtb; }
  static bodies::TruthPlant* plant_;
  static bodies::StaticSolver* solver_;
  static PaperCalibration* calibration_;
};
bodies::TruthPlant* DefaultAntennaCalibration::plant_ = nullptr;
bodies::StaticSolver* DefaultAntennaCalibration::solver_ = nullptr;
PaperCalibration* DefaultAntennaCalibration::calibration_ = nullptr;

TEST_F(DefaultAntennaCalibration, NodalInfluenceHasTable1sMagnitudeAndLayout) {
  EXPECT_GT(ratio("Table 1 Z: Frobenius norm"), 1 / 1.5);
  EXPECT_LT(ratio("Table 1 Z: Frobenius norm"), 1.5);
  EXPECT_GE(rtb("Table 1 Z: correlation with the printed matrix"), 0.9);
}

TEST_F(DefaultAntennaCalibration, EquinoxDeformationIsThePapersRegime) {
  // The paper does not say which moment of the equinox day its case is: RTB's figures at noon and in the eclipse
  // bracket the day (docs/paper-calibration.md). Each paper figure must lie within the calibration factor 1.5 of
  // that range, and the eclipse's largest node must reach 60 um (the paper: more than 90).
  for (const char* f : {"RMS at the eight nodes", "RMS over the panel", "largest node displacement"}) {
    const double noon = rtb(std::string("equinox 12 h: ") + f), eclipse = rtb(std::string("equinox 0 h (eclipse): ") + f);
    const double paper = calibration_->row(std::string("equinox 12 h: ") + f).paper;
    EXPECT_GE(paper, std::min(noon, eclipse) / 1.5) << f;
    EXPECT_LE(paper, std::max(noon, eclipse) * 1.5) << f;
  }
  EXPECT_GE(rtb("equinox 0 h (eclipse): largest node displacement"), 60.0);
}

TEST_F(DefaultAntennaCalibration, LqrWithTheDefaultStacksCorrectsAtLeastAsWellAsThePaper) {
  // From the noon case, within 5 adjustments and without a clipped command.
  EXPECT_GE(rtb("equinox 12 h: adjustment, RMS reduction at the eight nodes"), 90.0);
  EXPECT_GE(rtb("equinox 12 h: adjustment, RMS reduction over the panel"), 60.0);
  EXPECT_LE(calibration_->adjustments, 5);
  EXPECT_FALSE(calibration_->clipped);
}

TEST(PaperCalibration, CorrelationIsPearsonsOverTheEntries) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 1, 2, 3, 4;
  b = 2 * a + Eigen::MatrixXd::Constant(2, 2, 5.0);  // an affine image: correlation 1 exactly
  EXPECT_NEAR(matrix_correlation(a, b), 1.0, 1e-15);
  EXPECT_NEAR(matrix_correlation(a, -b), -1.0, 1e-15);
}

}  // namespace
}  // namespace rtb::verify
