// Assertion helpers in the manner of manif's EXPECT_EIGEN_NEAR: on failure
// they print both sides and the tolerance.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <string>

namespace bedflow::material::test {

inline ::testing::AssertionResult relativelyNear(const char* expectedExpr, const char* actualExpr,
                                                 const char* tolExpr, double expected, double actual,
                                                 double tolerance) {
    const double rel = std::abs(actual - expected) / std::abs(expected);
    if (std::isfinite(actual) && rel <= tolerance) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << actualExpr << " = " << actual << " differs from " << expectedExpr << " = " << expected
      << " by " << 100 * rel << " %, more than " << tolExpr << " = " << 100 * tolerance << " %";
    return ::testing::AssertionFailure() << s.str();
}

inline ::testing::AssertionResult eigenNear(const char* aExpr, const char* bExpr, const char* tolExpr,
                                            const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            double tolerance) {
    if (a.rows() != b.rows() || a.cols() != b.cols())
        return ::testing::AssertionFailure() << aExpr << " and " << bExpr << " differ in size";
    const double d = (a - b).cwiseAbs().maxCoeff();
    if (d <= tolerance) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << aExpr << " =\n" << a << "\n" << bExpr << " =\n" << b << "\nmax |difference| " << d
      << " > " << tolExpr << " = " << tolerance;
    return ::testing::AssertionFailure() << s.str();
}

} // namespace bedflow::material::test

//- |actual - expected| / |expected| <= tolerance, printing both values.
#define EXPECT_RELATIVE_NEAR(expected, actual, tolerance) \
    EXPECT_PRED_FORMAT3(::bedflow::material::test::relativelyNear, expected, actual, tolerance)
#define EXPECT_EIGEN_NEAR(a, b, tolerance) \
    EXPECT_PRED_FORMAT3(::bedflow::material::test::eigenNear, a, b, tolerance)
